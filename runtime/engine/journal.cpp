#include "runtime/engine/journal.h"

#include <nlohmann/json.hpp>

#include "runtime/engine/report_codec.h"

namespace csl::runtime {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS progress(
  id         INTEGER PRIMARY KEY CHECK (id = 1),
  next_cycle INTEGER NOT NULL,
  next_rpl   INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS patches(
  number         INTEGER PRIMARY KEY,
  file           TEXT NOT NULL,
  hash           TEXT NOT NULL,
  outcome        TEXT NOT NULL CHECK (outcome IN ('applied', 'rejected')),
  failed_command INTEGER,
  diagnostics    TEXT NOT NULL,
  cycle          INTEGER NOT NULL,
  time           REAL NOT NULL,
  text           TEXT);
CREATE TABLE IF NOT EXISTS firings(
  seq            INTEGER PRIMARY KEY AUTOINCREMENT,
  cycle          INTEGER NOT NULL,
  time           REAL NOT NULL,
  transition     TEXT NOT NULL,
  tokens_removed TEXT NOT NULL,
  tasks_created  TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS firings_cycle ON firings(cycle);
CREATE TABLE IF NOT EXISTS ccs_reports(
  cycle  INTEGER PRIMARY KEY,
  time   REAL NOT NULL,
  report TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS task_events(
  seq         INTEGER PRIMARY KEY AUTOINCREMENT,
  cycle       INTEGER NOT NULL,
  time        REAL NOT NULL,
  task        TEXT NOT NULL,
  mission     TEXT NOT NULL,
  from_status TEXT,
  to_status   TEXT NOT NULL,
  agent       TEXT NOT NULL,
  cause       TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS task_events_task ON task_events(task);
)sql";

std::string refs_json(const std::vector<TaskRef>& refs) {
  nlohmann::json j = nlohmann::json::array();
  for (const TaskRef& r : refs) j.push_back({{"task", r.task}, {"mission", r.mission}});
  return j.dump();
}

bool fail(sql::Database& db, std::string& error, const std::string& what) {
  error = "journal: " + what + ": " + db.error();
  return false;
}

std::optional<std::string> meta_value(sql::Database& db, const char* key) {
  auto stmt = sql::Statement::prepare(db, "SELECT value FROM meta WHERE key = ?");
  if (!stmt) return std::nullopt;
  stmt->bind(1, std::string_view(key));
  if (stmt->step() != sql::Statement::Step::Row) return std::nullopt;
  return stmt->column_text(0);
}

}  // namespace

std::optional<Journal> Journal::open(const std::string& path, bool sync, std::string& error) {
  auto db = sql::Database::open(path, error);
  if (!db) {
    error = path + ": cannot open journal: " + error;
    return std::nullopt;
  }
  // WAL: a commit is one append to the log; synchronous=FULL: it is on disk when COMMIT
  // returns, so a committed cycle survives kill -9 and power loss.
  if (!db->exec("PRAGMA journal_mode=WAL") ||
      !db->exec(sync ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=OFF") ||
      !db->exec(kSchema)) {
    error = path + ": cannot set up journal: " + db->error();
    return std::nullopt;
  }
  Journal journal(std::move(*db));
  if (auto version = meta_value(journal.db_, "schema_version")) {
    if (*version != std::to_string(kSchemaVersion)) {
      error = path + ": journal schema version " + *version + " is not " +
              std::to_string(kSchemaVersion) + " (written by another version of cslrun)";
      return std::nullopt;
    }
  }
  return journal;
}

std::optional<JournalSetup> Journal::setup() {
  auto period = meta_value(db_, "period");
  if (!period) return std::nullopt;
  JournalSetup s;
  s.period = std::stod(*period);
  s.initial_name = meta_value(db_, "initial_name").value_or("");
  s.initial_text = meta_value(db_, "initial_text").value_or("");
  s.rpl_dir = meta_value(db_, "rpl_dir").value_or("");
  return s;
}

bool Journal::initialize(const JournalSetup& setup,
                         const std::vector<TaskEventRecord>& initial_tasks, std::string& error) {
  sql::Transaction tx(db_);
  if (!tx.began()) return fail(db_, error, "cannot begin");
  auto stmt = sql::Statement::prepare(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  if (!stmt) return fail(db_, error, "prepare");
  auto put = [&](std::string_view key, const std::string& value) {
    return stmt->bind(1, key).bind(2, std::string_view(value)).run();
  };
  char period[64];
  std::snprintf(period, sizeof period, "%.17g", setup.period);
  if (!put("schema_version", std::to_string(kSchemaVersion)) || !put("period", period) ||
      !put("initial_name", setup.initial_name) || !put("initial_text", setup.initial_text) ||
      !put("rpl_dir", setup.rpl_dir)) {
    return fail(db_, error, "cannot record setup");
  }
  if (!db_.exec("INSERT OR REPLACE INTO progress(id, next_cycle, next_rpl) VALUES(1, 0, 1)")) {
    return fail(db_, error, "cannot record progress");
  }
  if (!insert_task_events(initial_tasks, 0, error)) return false;
  if (!tx.commit()) return fail(db_, error, "cannot commit");
  return true;
}

JournalProgress Journal::progress() {
  JournalProgress p;
  auto stmt = sql::Statement::prepare(db_, "SELECT next_cycle, next_rpl FROM progress WHERE id = 1");
  if (stmt && stmt->step() == sql::Statement::Step::Row) {
    p.next_cycle = stmt->column_int(0);
    p.next_rpl = stmt->column_int(1);
  }
  return p;
}

bool Journal::insert_task_events(const std::vector<TaskEventRecord>& events, std::int64_t cycle,
                                 std::string& error) {
  if (events.empty()) return true;
  auto stmt = sql::Statement::prepare(
      db_,
      "INSERT INTO task_events(cycle, time, task, mission, from_status, to_status, agent, cause)"
      " VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
  if (!stmt) return fail(db_, error, "prepare task_events");
  for (const TaskEventRecord& e : events) {
    stmt->bind(1, cycle).bind(2, e.time).bind(3, std::string_view(e.task));
    stmt->bind(4, std::string_view(e.mission));
    if (e.from) {
      stmt->bind(5, ir::to_string(*e.from));
    } else {
      stmt->bind_null(5);
    }
    stmt->bind(6, ir::to_string(e.to)).bind(7, std::string_view(e.agent));
    stmt->bind(8, std::string_view(e.cause));
    if (!stmt->run()) return fail(db_, error, "cannot record task event");
  }
  return true;
}

bool Journal::commit_cycle(const CycleRecord& c, std::string& error) {
  sql::Transaction tx(db_);
  if (!tx.began()) return fail(db_, error, "cannot begin");
  if (c.patch) {
    const PatchRecord& p = *c.patch;
    auto stmt = sql::Statement::prepare(
        db_,
        "INSERT INTO patches(number, file, hash, outcome, failed_command, diagnostics, cycle,"
        " time, text) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)");
    if (!stmt) return fail(db_, error, "prepare patches");
    stmt->bind(1, p.number).bind(2, std::string_view(p.file)).bind(3, std::string_view(p.hash));
    stmt->bind(4, std::string_view(p.applied ? "applied" : "rejected"));
    if (p.failed_command) {
      stmt->bind(5, *p.failed_command);
    } else {
      stmt->bind_null(5);
    }
    stmt->bind(6, std::string_view(p.diagnostics)).bind(7, c.cycle).bind(8, c.time);
    if (!p.hash.empty()) {  // the file was read (unreadable files have no text)
      stmt->bind(9, std::string_view(p.text));
    } else {
      stmt->bind_null(9);
    }
    if (!stmt->run()) return fail(db_, error, "cannot record patch " + p.file);
  }
  if (!c.firings.empty()) {
    auto stmt = sql::Statement::prepare(
        db_,
        "INSERT INTO firings(cycle, time, transition, tokens_removed, tasks_created)"
        " VALUES(?, ?, ?, ?, ?)");
    if (!stmt) return fail(db_, error, "prepare firings");
    for (const FiringRecord& f : c.firings) {
      stmt->bind(1, c.cycle).bind(2, c.time).bind(3, std::string_view(f.transition));
      stmt->bind(4, std::string_view(refs_json(f.removed)));
      stmt->bind(5, std::string_view(refs_json(f.created)));
      if (!stmt->run()) return fail(db_, error, "cannot record firing");
    }
  }
  if (c.report) {
    auto stmt = sql::Statement::prepare(
        db_, "INSERT INTO ccs_reports(cycle, time, report) VALUES(?, ?, ?)");
    if (!stmt) return fail(db_, error, "prepare ccs_reports");
    stmt->bind(1, c.cycle).bind(2, c.time).bind(3, std::string_view(encode_report(*c.report)));
    if (!stmt->run()) return fail(db_, error, "cannot record CCS report");
  }
  if (!insert_task_events(c.task_events, c.cycle, error)) return false;
  auto stmt = sql::Statement::prepare(
      db_, "UPDATE progress SET next_cycle = ?, next_rpl = ? WHERE id = 1");
  if (!stmt || !stmt->bind(1, c.cycle + 1).bind(2, c.next_rpl).run()) {
    return fail(db_, error, "cannot record progress");
  }
  if (!tx.commit()) return fail(db_, error, "cannot commit cycle " + std::to_string(c.cycle));
  return true;
}

bool Journal::replay(const std::function<bool(const ReplayStep&)>& step, std::string& error) {
  // The three inputs merged in cycle order; within a cycle: patch, firings, report (the
  // order of the Publisher cycle).
  auto stmt = sql::Statement::prepare(db_, R"sql(
      SELECT cycle, 0 AS phase, time, file, text, outcome FROM patches WHERE text IS NOT NULL
      UNION ALL
      SELECT cycle, 1, MIN(time), NULL, NULL, json_group_array(transition)
        FROM (SELECT * FROM firings ORDER BY seq) GROUP BY cycle
      UNION ALL
      SELECT cycle, 2, time, NULL, report, NULL FROM ccs_reports
      ORDER BY 1, 2)sql");
  if (!stmt) return fail(db_, error, "prepare replay");
  while (true) {
    auto s = stmt->step();
    if (s == sql::Statement::Step::Done) return true;
    if (s == sql::Statement::Step::Error) return fail(db_, error, "replay");
    ReplayStep r;
    r.cycle = stmt->column_int(0);
    r.time = stmt->column_double(2);
    switch (stmt->column_int(1)) {
      case 0:
        r.kind = ReplayStep::Kind::Patch;
        r.file = stmt->column_text(3);
        r.text = stmt->column_text(4);
        r.applied = stmt->column_text(5) == "applied";
        break;
      case 1: {
        r.kind = ReplayStep::Kind::Firings;
        auto list = nlohmann::json::parse(stmt->column_text(5), nullptr, false);
        if (list.is_discarded() || !list.is_array()) {
          error = "journal: malformed firing list in cycle " + std::to_string(r.cycle);
          return false;
        }
        for (const auto& t : list) {
          if (!t.is_string()) {
            error = "journal: malformed firing list in cycle " + std::to_string(r.cycle);
            return false;
          }
          r.transitions.push_back(t.get<std::string>());
        }
        break;
      }
      default: {
        r.kind = ReplayStep::Kind::Report;
        auto report = decode_report(stmt->column_text(4), error);
        if (!report) return false;
        r.report = std::move(*report);
        break;
      }
    }
    if (!step(r)) return false;
  }
}

Journal::Totals Journal::totals() {
  Totals t;
  auto stmt = sql::Statement::prepare(db_, R"sql(
      SELECT (SELECT COUNT(*) FROM patches WHERE outcome = 'applied'),
             (SELECT COUNT(*) FROM patches WHERE outcome = 'rejected'),
             (SELECT COUNT(*) FROM firings))sql");
  if (stmt && stmt->step() == sql::Statement::Step::Row) {
    t.applied = stmt->column_int(0);
    t.rejected = stmt->column_int(1);
    t.firings = stmt->column_int(2);
  }
  return t;
}

}  // namespace csl::runtime
