// kill -9 at random moments: a run killed and restarted several times ends in exactly the
// state of a run that was never interrupted (docs/ENGINE.md, "Recovery").
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "runtime/engine/sqlite_db.h"
#include "tests/runtime_engine/child_process.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;

constexpr int kFiles = 60;
constexpr const char* kUntil = "60";  // 241 cycles

std::vector<std::string> args_for(const TempDir& tmp, const std::string& name) {
  return {"--rpl-dir", tmp / (name + "-rpl"), "--out",     tmp / (name + "-out"),
          "--clock",   "simulated",           "--until",   kUntil,
          "--test-ccs", tmp / "ccs.txt",      "--quiet",
          "--no-sync"};
}

void fill_folder(const std::string& dir) {
  std::filesystem::create_directories(dir);
  auto files = busy_scenario(kFiles);
  for (std::size_t i = 0; i < files.size(); ++i) {
    publish_rpl(dir, static_cast<int>(i + 1), files[i]);
  }
}

TEST(CrashRecovery, KilledAtRandomMomentsEndsLikeAnUninterruptedRun) {
  TempDir tmp;
  write_file(tmp / "ccs.txt", kBusyCcsScript);
  fill_folder(tmp / "a-rpl");
  fill_folder(tmp / "b-rpl");

  std::string out;
  ASSERT_EQ(run_program(CSLRUN_PATH, args_for(tmp, "a"), out), 0) << out;

  // The first kill comes after a random few milliseconds (start-up, replay, the first
  // cycles); each later one once the journal shows a randomly chosen cycle committed,
  // plus a random fraction of a cycle, so kills land in every phase of the cycle and
  // inside commits.
  std::mt19937 random(20261213);
  const std::int64_t last_cycle = 240;
  auto committed = [&]() -> std::int64_t {  // 0 while the journal is being created
    if (!exists(tmp / "b-out/journal.sqlite")) return 0;
    std::string error;
    auto db = sql::Database::open(tmp / "b-out/journal.sqlite", error);
    if (!db) return 0;
    auto stmt = sql::Statement::prepare(*db, "SELECT next_cycle FROM progress");
    if (!stmt || stmt->step() != sql::Statement::Step::Row) return 0;
    return stmt->column_int(0);
  };
  int killed_mid_run = 0;
  for (int attempt = 0; attempt < 7; ++attempt) {
    const std::int64_t from = committed();
    Child child(CSLRUN_PATH, args_for(tmp, "b"), tmp / "b.log");
    ASSERT_TRUE(child.started());
    if (attempt == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(random() % 20));
    } else {
      const std::int64_t target =
          from + 3 + static_cast<std::int64_t>(random() % std::max<std::int64_t>(1, (last_cycle - from) / 3));
      for (int i = 0; i < 5000 && committed() < target; ++i) {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      }
      std::this_thread::sleep_for(std::chrono::microseconds(random() % 3000));
    }
    child.kill(SIGKILL);
    if (child.wait() == 128 + SIGKILL) ++killed_mid_run;
  }
  ASSERT_EQ(run_program(CSLRUN_PATH, args_for(tmp, "b"), out), 0) << out;
  EXPECT_GE(killed_mid_run, 5) << "the run was too quick to be interrupted";

  for (const char* name : {"controller.xml", "tasks.xml", "tokens.xml", "resources.xml"}) {
    EXPECT_EQ(read_file(tmp / ("b-out/" + std::string(name))),
              read_file(tmp / ("a-out/" + std::string(name))))
        << name;
  }
  const char* history =
      "SELECT cycle, time, task, mission, from_status, to_status, agent, cause FROM task_events "
      "ORDER BY seq";
  EXPECT_EQ(journal_rows(tmp / "b-out", history), journal_rows(tmp / "a-out", history));
  const char* patches = "SELECT number, outcome, cycle, hash FROM patches ORDER BY number";
  EXPECT_EQ(journal_rows(tmp / "b-out", patches), journal_rows(tmp / "a-out", patches));
  EXPECT_EQ(journal_rows(tmp / "b-out", "SELECT count(*) FROM patches"),
            std::vector<std::string>{std::to_string(kFiles)});
  const char* firings = "SELECT cycle, transition, tokens_removed, tasks_created FROM firings";
  EXPECT_EQ(journal_rows(tmp / "b-out", firings), journal_rows(tmp / "a-out", firings));
  EXPECT_GT(journal_rows(tmp / "a-out", firings).size(), 20u);
}

}  // namespace
}  // namespace csl::runtime
