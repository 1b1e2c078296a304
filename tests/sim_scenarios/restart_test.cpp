// Restarting a --sim run on the same --out (docs/ENGINE.md, "Timed patches and restarts"):
// a timed patch is submitted once however often the command runs, and since the simulated
// fleet cannot continue from the journal, a run that has committed cycles is refused with
// a clear message rather than flown again from the fleet file.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>

#include "runtime/engine/sqlite_db.h"
#include "tests/runtime_engine/child_process.h"
#include "tests/sim_scenarios/scenario_fixture.h"

namespace csl::sim_runner::testing {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("csl-restart-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

std::vector<std::string> fig8(std::vector<std::string> extra) {
  std::vector<std::string> args = {"--fleet", example("fleets/one-uav.xml"),
                                   "--patch", "0:" + example("fig8/1.xml"),
                                   "--patch", "120:" + example("fig8/2.xml"),
                                   "--patch", "140:" + example("fig8/3.xml")};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::int64_t journal_count(const std::filesystem::path& out, const char* sql_text) {
  std::string error;
  auto db = runtime::sql::Database::open((out / "journal.sqlite").string(), error,
                                         runtime::sql::Database::Mode::Existing);
  if (!db) return -1;
  auto stmt = runtime::sql::Statement::prepare(*db, sql_text);
  if (!stmt || stmt->step() != runtime::sql::Statement::Step::Row) return -1;
  return stmt->column_int(0);
}

TEST(SimRestart, ThreeRunsOfOneCommandApplyEachTimedPatchOnce) {
  const auto dir = fresh_dir("three-runs");
  const auto args = fig8({"--until", "done"});
  ScenarioRun first = run_sim_in(dir, args);
  ASSERT_EQ(first.code, 0) << first.err;
  for (int again = 0; again < 2; ++again) {
    ScenarioRun run = run_sim_in(dir, args);
    EXPECT_EQ(run.code, 1) << run.err;
    EXPECT_NE(run.err.find("its CCS cannot resume from the journal"), std::string::npos)
        << run.err;
  }
  EXPECT_EQ(files_in(dir / "rpl"), (std::vector<std::string>{"1.xml", "2.xml", "3.xml"}));
  EXPECT_EQ(journal_count(dir / "out", "SELECT count(*) FROM patches WHERE outcome = 'applied'"),
            3);
  EXPECT_EQ(journal_count(dir / "out", "SELECT count(*) FROM submissions"), 3);
  std::filesystem::remove_all(dir);
}

TEST(SimRestart, RestartAfterKill9IsRefusedAndNothingIsSubmittedAgain) {
  const auto dir = fresh_dir("kill");
  std::vector<std::string> args = {"--sim", "--rpl-dir", (dir / "rpl").string(), "--out",
                                   (dir / "out").string(), "--no-sync", "-q"};
  for (const std::string& a : fig8({"--until", "done", "--realtime", "--period", "0.05"})) {
    args.push_back(a);
  }
  std::filesystem::create_directories(dir);
  {
    runtime::testing::Child child(CSLRUN_PATH, args, (dir / "run.log").string());
    // Killed once a few cycles are committed (the first patch is submitted at 0 s).
    for (int i = 0; i < 500 && journal_count(dir / "out", "SELECT next_cycle FROM progress") < 5;
         ++i) {
      ::usleep(10000);
    }
    child.kill(SIGKILL);
    EXPECT_EQ(child.wait(), 128 + SIGKILL);
  }
  std::string output;
  EXPECT_EQ(runtime::testing::run_program(CSLRUN_PATH, args, output), 1) << output;
  EXPECT_NE(output.find("this run already ran to"), std::string::npos) << output;
  EXPECT_NE(output.find("the simulated fleet would start again from its file"), std::string::npos)
      << output;
  EXPECT_EQ(files_in(dir / "rpl"), std::vector<std::string>{"1.xml"});
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace csl::sim_runner::testing
