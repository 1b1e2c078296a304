// The journal refuses what it cannot trust: files that are not its own, values a damaged
// or hand-edited file holds, and numbers JSON cannot carry (docs/ENGINE.md, "Durability").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "runtime/engine/journal.h"
#include "runtime/engine/sqlite_db.h"
#include "tests/runtime_engine/engine_fixture.h"
#include "runtime/engine/ccs_port.h"

namespace csl::runtime {
namespace {

using namespace testing;

// An engine run on tmp/rpl, tmp/out: one applied patch with a task, a CCS report.
class JournalFixture : public ::testing::Test {
 protected:
  void SetUp() override { setup_ = {tmp_ / "rpl", tmp_ / "out"}; }
  Engine::OpenResult open(CcsPort& port) { return Engine::open(setup_.config(), port, writer_); }
  std::string journal_path() const { return setup_.out_dir + "/journal.sqlite"; }
  void run_once() {
    auto ccs = make_test_ccs("at 0.5 assign a1 uav1\n");
    auto opened = open(*ccs);
    ASSERT_TRUE(opened.engine) << opened.error;
    publish_rpl(setup_.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
    std::string error;
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(opened.engine->run_cycle(error)) << error;
  }
  void edit(const std::string& sql) {
    std::string error;
    auto db = sql::Database::open(journal_path(), error, sql::Database::Mode::Existing);
    ASSERT_TRUE(db) << error;
    ASSERT_TRUE(db->exec(sql)) << db->error();
  }
  // The error of opening an engine on the journal as it is now.
  std::string open_error() {
    runtime::NullCcs null;
    auto opened = open(null);
    EXPECT_FALSE(opened.engine);
    return opened.error;
  }

  TempDir tmp_;
  EngineSetup setup_;
  PosixFileWriter writer_{SyncMode::None};
};

TEST_F(JournalFixture, RefusesAnEmptyJournalFile) {
  std::filesystem::create_directories(setup_.out_dir);
  write_file(journal_path(), "");
  const std::string error = open_error();
  EXPECT_NE(error.find("journal.sqlite: not a cslrun journal (the file is empty)"),
            std::string::npos)
      << error;
  EXPECT_EQ(std::filesystem::file_size(journal_path()), 0u) << "not adopted";
}

TEST_F(JournalFixture, RefusesAForeignSqliteDatabase) {
  std::filesystem::create_directories(setup_.out_dir);
  {
    std::string error;
    auto db = sql::Database::open(journal_path(), error);
    ASSERT_TRUE(db && db->exec("CREATE TABLE photos(id INTEGER); INSERT INTO photos VALUES(1)"));
  }
  const std::string error = open_error();
  EXPECT_NE(error.find("not a cslrun journal (an SQLite database of another program"),
            std::string::npos)
      << error;
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT name FROM sqlite_master"),
            std::vector<std::string>{"photos"})
      << "nothing was added to it";
}

TEST_F(JournalFixture, RefusesAFileThatIsNotSqlite) {
  std::filesystem::create_directories(setup_.out_dir);
  write_file(journal_path(), "hello, this is a text file\n");
  const std::string error = open_error();
  EXPECT_NE(error.find("not a cslrun journal"), std::string::npos) << error;
  EXPECT_EQ(read_file(journal_path()), "hello, this is a text file\n");
}

TEST_F(JournalFixture, RefusesAJournalThatIsASymbolicLink) {
  run_once();
  std::filesystem::rename(journal_path(), tmp_ / "elsewhere.sqlite");
  std::filesystem::create_symlink(tmp_ / "elsewhere.sqlite", journal_path());
  const std::string error = open_error();
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
}

TEST_F(JournalFixture, RefusesLinkedWalOrShmFilesAndLeavesTheirTargetsAlone) {
  std::filesystem::create_directories(setup_.out_dir);
  write_file(tmp_ / "victim", "precious");
  for (const char* suffix : {"-wal", "-shm"}) {
    std::filesystem::create_symlink(tmp_ / "victim", journal_path() + suffix);
    const std::string error = open_error();
    EXPECT_NE(error.find(std::string("journal.sqlite") + suffix + ": not a regular file"),
              std::string::npos)
        << error;
    std::filesystem::remove(journal_path() + suffix);
  }
  EXPECT_EQ(read_file(tmp_ / "victim"), "precious");
}

TEST_F(JournalFixture, AJournalInAFolderReachedThroughALinkIsUsed) {
  std::filesystem::create_directories(tmp_ / "real");
  std::filesystem::create_symlink(tmp_ / "real", tmp_ / "linked");
  setup_.out_dir = tmp_ / "linked/out";
  run_once();
  runtime::NullCcs null;
  auto again = open(null);
  ASSERT_TRUE(again.engine) << again.error;
  EXPECT_TRUE(again.engine->recovered());
  EXPECT_TRUE(std::filesystem::is_regular_file(tmp_ / "real/out/journal.sqlite"));
}

TEST_F(JournalFixture, ANewJournalIsCreatedWholeWithNoTemporaryLeft) {
  run_once();
  for (const auto& e : std::filesystem::directory_iterator(setup_.out_dir)) {
    EXPECT_FALSE(e.path().filename().string().ends_with(".tmp")) << e.path();
  }
  EXPECT_EQ(journal_rows(setup_.out_dir, "PRAGMA application_id"),
            std::vector<std::string>{std::to_string(Journal::kApplicationId)});
}

// Each damaged value: the SQL that damages it and a phrase of the message.
struct Damage {
  const char* sql;
  const char* message;
};

TEST_F(JournalFixture, EveryDamagedValueIsAClearErrorNotACrash) {
  run_once();
  const std::string pristine = tmp_ / "pristine.sqlite";
  std::filesystem::copy_file(journal_path(), pristine);
  const Damage damages[] = {
      {"UPDATE meta SET value = 'abc' WHERE key = 'period'", "meta.period is 'abc'"},
      {"UPDATE meta SET value = '1e400' WHERE key = 'period'", "meta.period is '1e400'"},
      {"UPDATE meta SET value = 'nan' WHERE key = 'period'", "meta.period is 'nan'"},
      {"UPDATE meta SET value = '-0.25' WHERE key = 'period'", "meta.period is '-0.25'"},
      {"DELETE FROM meta WHERE key = 'rpl_dir'", "meta lacks"},
      {"UPDATE patches SET file = 'abc'", "patches.file of patch 1 is 'abc', not '1.xml'"},
      {"UPDATE patches SET file = '12345678901234567890'", "is '12345678901234567890'"},
      {"UPDATE patches SET time = 'nan'", "not a finite time"},
      {"UPDATE progress SET next_cycle = 'abc'", "progress.next_cycle is 'abc'"},
      {"UPDATE progress SET next_rpl = 0", "progress.next_rpl is '0'"},
      {"DELETE FROM progress", "the progress row is missing"},
      {"UPDATE ccs_reports SET report = replace(report, '\"cost\":0.0', '\"cost\":null')",
       "the CCS report of cycle 2"},
      {"UPDATE ccs_reports SET report = replace(report, '\"cost\":0.0', '\"cost\":1e400')",
       "the CCS report of cycle 2"},
      {"UPDATE ccs_reports SET time = 'abc'", "not a finite time"},
      {"UPDATE meta SET value = '7' WHERE key = 'schema_version'", "schema version 7"},
  };
  for (const Damage& d : damages) {
    std::filesystem::copy_file(pristine, journal_path(),
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::remove(journal_path() + "-wal");
    std::filesystem::remove(journal_path() + "-shm");
    edit(d.sql);
    const std::string error = open_error();
    EXPECT_NE(error.find(d.message), std::string::npos) << d.sql << "\n" << error;
  }
}

// A port that reports a NaN cost for task a1 once it knows it.
class NanCcs final : public CcsPort {
 public:
  void publish(const ir::TaskState& changed) override {
    for (const ir::TaskRecord& t : changed.tasks) known_ = known_ || t.id == "a1";
  }
  CcsReport collect() override {
    CcsReport report;
    if (!known_) return report;
    ir::TaskRecord t;
    t.id = "a1";
    t.mission = "A";
    t.status = ir::TaskStatus::Assigned;
    t.agent_id = "uav1";
    t.cost = std::numeric_limits<double>::quiet_NaN();
    report.task_updates.push_back(t);
    return report;
  }

 private:
  bool known_ = false;
};

TEST_F(JournalFixture, NeverJournalsANonFiniteNumber) {
  NanCcs nan;
  {
    auto opened = open(nan);
    ASSERT_TRUE(opened.engine) << opened.error;
    publish_rpl(setup_.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
    // The engine drops the CCS's record with a NaN before applying it (report_codec.h),
    // so the cycle commits and nothing non-finite reaches the journal.
    std::string error;
    EXPECT_TRUE(opened.engine->run_cycle(error)) << error;
    EXPECT_EQ(opened.engine->state().task(opened.engine->state().find_task("a1")).status,
              ir::TaskStatus::Todo);
  }
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT count(*) FROM ccs_reports"),
            std::vector<std::string>{"0"});
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT next_cycle FROM progress"),
            std::vector<std::string>{"1"});
  // The journal stays usable: a restart with a sane CCS takes the file again.
  runtime::NullCcs null;
  auto again = open(null);
  ASSERT_TRUE(again.engine) << again.error;
  std::string error;
  ASSERT_TRUE(again.engine->run_cycle(error)) << error;
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, outcome FROM patches"),
            std::vector<std::string>{"1|applied"});
}

}  // namespace
}  // namespace csl::runtime
