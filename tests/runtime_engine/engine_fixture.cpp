#include "tests/runtime_engine/engine_fixture.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "runtime/engine/sqlite_db.h"
#include "support/diagnostic_printer.h"

namespace csl::runtime::testing {

namespace fs = std::filesystem;

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

void publish_rpl(const std::string& dir, int number, const std::string& text) {
  std::string final_path = (fs::path(dir) / (std::to_string(number) + ".xml")).string();
  write_file(final_path + ".tmp", text);
  fs::rename(final_path + ".tmp", final_path);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool exists(const std::string& path) { return fs::exists(path); }

std::string rpl(const std::vector<std::string>& commands) {
  std::string text = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<RPL>\n";
  for (const std::string& c : commands) text += "  " + c + "\n";
  return text + "</RPL>\n";
}

std::string add_visit(const std::string& mid, double lat, double lon) {
  return fmt::format(
      "<ADD_ACTION><MISSION mid=\"{}\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\">"
      "<POINT LAT=\"{}\" LON=\"{}\"/></TRAVEL></MISSION></ADD_ACTION>",
      mid, lat, lon);
}

std::string add_token(const std::string& mid, const std::string& task) {
  return fmt::format("<ADD_ACTION><TOKEN mid=\"{}\" id=\"{}\"/></ADD_ACTION>", mid, task);
}

std::string add_transition(const std::string& id) {
  return fmt::format("<ADD_ACTION><TRANSITION id=\"{}\"/></ADD_ACTION>", id);
}

std::string add_iarc(const std::string& id, const std::string& mission,
                     const std::string& transition, const std::string& status, double timer) {
  std::string condition = status.empty() ? fmt::format("<CONDITION timer=\"{}\"/>", timer)
                                         : fmt::format("<CONDITION onStatus=\"{}\"/>", status);
  return fmt::format(
      "<ADD_ACTION><IARC id=\"{}\" mission=\"{}\" transition=\"{}\">{}<ACTION remove=\"one\"/>"
      "</IARC></ADD_ACTION>",
      id, mission, transition, condition);
}

std::string add_oarc(const std::string& id, const std::string& transition,
                     const std::string& mission) {
  return fmt::format(
      "<ADD_ACTION><OARC id=\"{}\" transition=\"{}\" mission=\"{}\"/></ADD_ACTION>", id,
      transition, mission);
}

std::string delete_element(const std::string& id, const std::string& kind) {
  if (kind.empty()) return fmt::format("<DELETE_ACTION id=\"{}\"/>", id);
  return fmt::format("<DELETE_ACTION id=\"{}\" kind=\"{}\"/>", id, kind);
}

std::unique_ptr<TestCcs> make_test_ccs(const std::string& script, double period) {
  SourceManager sources;
  Diagnostics diags;
  SourceId id = sources.add("script.txt", script);
  auto parsed = parse_test_ccs_script(sources, id, diags);
  if (!parsed) {
    std::ostringstream out;
    print_diagnostics(out, sources, diags);
    ADD_FAILURE() << out.str();
    return nullptr;
  }
  return std::make_unique<TestCcs>(std::move(*parsed), period);
}

EngineConfig EngineSetup::config() const {
  EngineConfig c;
  c.rpl_dir = rpl_dir;
  c.out_dir = out_dir;
  c.idle_commit_seconds = 0;  // commit every cycle: tests look at the journal
  c.sync = sync;
  return c;
}

std::string task_status(const CslState& state, const std::string& task) {
  TaskId id = state.find_task(task);
  if (!id.valid()) return "";
  return std::string(ir::to_string(state.task(id).status));
}

std::vector<std::string> journal_rows(const std::string& out_dir, const std::string& query) {
  std::string error;
  auto db = sql::Database::open((fs::path(out_dir) / "journal.sqlite").string(), error);
  EXPECT_TRUE(db.has_value()) << error;
  std::vector<std::string> rows;
  if (!db) return rows;
  auto stmt = sql::Statement::prepare(*db, query);
  EXPECT_TRUE(stmt.has_value()) << db->error();
  if (!stmt) return rows;
  const int columns = stmt->column_count();
  while (stmt->step() == sql::Statement::Step::Row) {
    std::string row;
    for (int i = 0; i < columns; ++i) {
      if (i > 0) row += "|";
      row += stmt->column_is_null(i) ? "NULL" : stmt->column_text(i);
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace csl::runtime::testing

namespace csl::runtime::testing {

std::vector<std::string> busy_scenario(int count) {
  std::vector<std::string> files;
  for (int i = 1; i <= count; ++i) {
    const std::string m = "M" + std::to_string(i);
    const std::string x = "X" + std::to_string(i);
    if (i % 5 == 0) {
      files.push_back("<RPL>\n" + add_visit(m) + "\n<ADD_ACTION>\n</RPL>\n");
      continue;
    }
    std::vector<std::string> commands{add_visit(m, 35.7 + 0.001 * i, -120.7),
                                      add_token(m, "t" + std::to_string(i)),
                                      add_transition(x),
                                      add_iarc("I" + std::to_string(i), m, x, "done"),
                                      add_oarc("O" + std::to_string(i), x, m)};
    if (i % 7 == 0) commands.push_back(delete_element("M" + std::to_string(i - 3), "MISSION"));
    files.push_back(rpl(commands));
  }
  return files;
}

}  // namespace csl::runtime::testing
