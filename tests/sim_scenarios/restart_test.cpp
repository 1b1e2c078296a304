// Restarting a --sim run on the same --out (docs/ENGINE.md, "Timed patches and restarts";
// docs/SIMULATOR.md, "Restarts"): a timed patch is submitted once however often the
// command runs, and the simulated fleet resumes by replaying the journaled run, so a run
// killed (kill -9, SIGTERM) and started again ends where the uninterrupted run ends, with
// the same task history. A restart with another fleet is refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/engine/sqlite_db.h"
#include "tests/common/temp_dir.h"
#include "tests/runtime_engine/child_process.h"
#include "tests/sim_scenarios/scenario_fixture.h"

namespace csl::sim_runner::testing {
namespace {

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

// The task history as rows of text, for comparing two runs.
std::vector<std::string> task_history(const std::filesystem::path& out) {
  std::vector<std::string> rows;
  std::string error;
  auto db = runtime::sql::Database::open((out / "journal.sqlite").string(), error,
                                         runtime::sql::Database::Mode::Existing);
  if (!db) return rows;
  auto stmt = runtime::sql::Statement::prepare(
      *db, "SELECT cycle, task, coalesce(from_status, '-'), to_status, coalesce(agent, '-'), "
           "cause FROM task_events ORDER BY seq");
  while (stmt && stmt->step() == runtime::sql::Statement::Step::Row) {
    std::string row;
    for (int c = 0; c < 6; ++c) row += stmt->column_text(c) + " ";
    rows.push_back(row);
  }
  return rows;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The uninterrupted run of fig8 at `period`: its last cycle and task history.
struct Reference {
  std::int64_t next_cycle = 0;
  std::vector<std::string> history;
};
Reference uninterrupted(const std::string& name, const std::string& period) {
  const test::TempDir dir("csl-restart-" + name);
  ScenarioRun run = run_sim_in(dir.path(), fig8({"--until", "done", "--period", period}));
  EXPECT_EQ(run.code, 0) << run.err;
  Reference r{journal_count(dir / "out", "SELECT next_cycle FROM progress"),
              task_history(dir / "out")};
  return r;
}

std::vector<std::string> binary_args(const std::filesystem::path& dir,
                                     std::vector<std::string> extra) {
  std::vector<std::string> args = {"--sim", "--rpl-dir", (dir / "rpl").string(), "--out",
                                   (dir / "out").string(), "--no-sync"};
  for (const std::string& a : fig8(std::move(extra))) args.push_back(a);
  return args;
}

// Waits (bounded) until the second timed patch (at 120 s) is journaled as submitted.
bool wait_for_second_patch(const std::filesystem::path& out, runtime::testing::Child& child) {
  for (int i = 0; i < 3000; ++i) {
    if (journal_count(out, "SELECT count(*) FROM submissions") >= 2) return true;
    if (child.poll()) return false;
    ::usleep(10000);
  }
  return false;
}

TEST(SimRestart, ThreeRunsOfOneCommandApplyEachTimedPatchOnceAndEndWhereTheFirstEnded) {
  const test::TempDir dir("csl-restart-three-runs");
  const auto args = fig8({"--until", "done"});
  ScenarioRun first = run_sim_in(dir.path(), args);
  ASSERT_EQ(first.code, 0) << first.err;
  const std::int64_t end = journal_count(dir / "out", "SELECT next_cycle FROM progress");
  const std::vector<std::string> history = task_history(dir / "out");
  for (int again = 0; again < 2; ++again) {
    ScenarioRun run = run_sim_in(dir.path(), args);
    EXPECT_EQ(run.code, 0) << run.err;
    EXPECT_EQ(journal_count(dir / "out", "SELECT next_cycle FROM progress"), end);
  }
  EXPECT_EQ(task_history(dir / "out"), history);
  EXPECT_EQ(files_in(dir / "rpl"), (std::vector<std::string>{"1.xml", "2.xml", "3.xml"}));
  EXPECT_EQ(journal_count(dir / "out", "SELECT count(*) FROM patches WHERE outcome = 'applied'"),
            3);
  EXPECT_EQ(journal_count(dir / "out", "SELECT count(*) FROM submissions"), 3);
}

TEST(SimRestart, ARunKilledWithSigkillResumesAndEndsWhereTheUninterruptedRunEnds) {
  const Reference reference = uninterrupted("kill-ref", "0.25");
  ASSERT_GT(reference.next_cycle, 0);
  const test::TempDir dir("csl-restart-kill");
  {
    // Paced (--speed) so that it is killed mid-run: after the second timed patch.
    runtime::testing::Child child(
        CSLRUN_PATH, binary_args(dir.path(), {"--until", "done", "--speed", "400", "-q"}),
        dir / "run.log");
    ASSERT_TRUE(wait_for_second_patch(dir / "out", child)) << read_text(dir / "run.log");
    child.kill(SIGKILL);
    EXPECT_EQ(child.wait(), 128 + SIGKILL);
  }
  ASSERT_LT(journal_count(dir / "out", "SELECT next_cycle FROM progress"), reference.next_cycle);
  // The same command again, unpaced (pacing is not part of the run).
  std::string output;
  EXPECT_EQ(runtime::testing::run_program(CSLRUN_PATH, binary_args(dir.path(), {"--until", "done"}),
                                          output),
            0)
      << output;
  EXPECT_NE(output.find("cycles of the CCS"), std::string::npos) << output;
  EXPECT_EQ(journal_count(dir / "out", "SELECT next_cycle FROM progress"), reference.next_cycle);
  EXPECT_EQ(task_history(dir / "out"), reference.history);
  EXPECT_EQ(files_in(dir / "rpl"), (std::vector<std::string>{"1.xml", "2.xml", "3.xml"}));
  EXPECT_EQ(journal_count(dir / "out", "SELECT count(*) FROM patches WHERE outcome = 'applied'"),
            3);
  EXPECT_EQ(journal_count(dir / "out", "SELECT count(*) FROM submissions"), 3);
}

TEST(SimRestart, AServedRunStoppedWithSigtermResumesWithServeAndEndsWhereTheUninterruptedRunEnds) {
  const Reference reference = uninterrupted("term-ref", "0.25");
  const test::TempDir dir("csl-restart-term");
  const auto served =
      binary_args(dir.path(), {"--until", "done", "--serve", "127.0.0.1:0", "--speed", "400"});
  {
    runtime::testing::Child child(CSLRUN_PATH, served, dir / "first.log");
    ASSERT_TRUE(wait_for_second_patch(dir / "out", child)) << read_text(dir / "first.log");
    child.kill(SIGTERM);
    EXPECT_EQ(child.wait(), 0) << read_text(dir / "first.log");
  }
  ASSERT_LT(journal_count(dir / "out", "SELECT next_cycle FROM progress"), reference.next_cycle);
  {
    // With --serve the run, once done, serves until stopped.
    runtime::testing::Child child(CSLRUN_PATH, served, dir / "second.log");
    bool stopped = false;
    for (int i = 0; i < 3000 && !stopped && !child.poll(); ++i) {
      stopped = read_text(dir / "second.log").find("cslrun: stopped:") != std::string::npos;
      if (!stopped) ::usleep(10000);
    }
    ASSERT_TRUE(stopped) << read_text(dir / "second.log");
    EXPECT_NE(read_text(dir / "second.log").find("resumed from the journal"), std::string::npos);
    child.kill(SIGTERM);
    EXPECT_EQ(child.wait(), 0) << read_text(dir / "second.log");
  }
  EXPECT_EQ(journal_count(dir / "out", "SELECT next_cycle FROM progress"), reference.next_cycle);
  EXPECT_EQ(task_history(dir / "out"), reference.history);
  EXPECT_EQ(files_in(dir / "rpl"), (std::vector<std::string>{"1.xml", "2.xml", "3.xml"}));
  EXPECT_EQ(journal_count(dir / "out", "SELECT count(*) FROM submissions"), 3);
}

// A target the fleet saw before the kill is not raised again by the replayed fleet.
TEST(SimRestart, ATargetSeenBeforeAKillIsNotRaisedAgainAfterTheRestart) {
  const auto search = [](const std::filesystem::path& dir, std::vector<std::string> extra) {
    std::vector<std::string> args = {"--sim", "--initial",
                                     example("search-revisit/search-revisit.csl"), "--fleet",
                                     example("fleets/two-uavs.xml"), "--target",
                                     "truck_seen:35.708:-120.78", "--rpl-dir",
                                     (dir / "rpl").string(), "--out", (dir / "out").string(),
                                     "--no-sync", "-q", "--until", "done"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  const test::TempDir ref("csl-restart-target-ref");
  std::string output;
  ASSERT_EQ(runtime::testing::run_program(CSLRUN_PATH, search(ref.path(), {}), output), 0)
      << output;
  const std::int64_t end = journal_count(ref / "out", "SELECT next_cycle FROM progress");
  const std::vector<std::string> history = task_history(ref / "out");
  const char* raised = "SELECT count(*) FROM signals WHERE cause = 'input'";
  ASSERT_EQ(journal_count(ref / "out", raised), 1);

  const test::TempDir dir("csl-restart-target");
  {
    runtime::testing::Child child(CSLRUN_PATH, search(dir.path(), {"--speed", "400"}),
                                  dir / "run.log");
    bool seen = false;
    for (int i = 0; i < 3000 && !seen && !child.poll(); ++i) {
      seen = journal_count(dir / "out", raised) >= 1;
      if (!seen) ::usleep(10000);
    }
    ASSERT_TRUE(seen) << read_text(dir / "run.log");
    child.kill(SIGKILL);
    child.wait();
  }
  ASSERT_LT(journal_count(dir / "out", "SELECT next_cycle FROM progress"), end);
  EXPECT_EQ(runtime::testing::run_program(CSLRUN_PATH, search(dir.path(), {}), output), 0)
      << output;
  EXPECT_EQ(journal_count(dir / "out", raised), 1);
  EXPECT_EQ(journal_count(dir / "out", "SELECT next_cycle FROM progress"), end);
  EXPECT_EQ(task_history(dir / "out"), history);
}

TEST(SimRestart, ARestartWithAnotherFleetIsRefusedBeforeAnythingIsSubmitted) {
  const test::TempDir dir("csl-restart-other-fleet");
  ScenarioRun first = run_sim_in(dir.path(), fig8({"--until", "130"}));
  ASSERT_EQ(first.code, 0) << first.err;
  std::vector<std::string> args = fig8({"--until", "done"});
  args[1] = example("fleets/two-uavs.xml");
  ScenarioRun again = run_sim_in(dir.path(), args);
  EXPECT_EQ(again.code, 1);
  EXPECT_NE(again.err.find("this run's CCS was set up otherwise (the fleet (--fleet, --vehicles, "
                           "--turn-radius) differs)"),
            std::string::npos)
      << again.err;
  ScenarioRun seed = run_sim_in(dir.path(), fig8({"--until", "done", "--seed", "7"}));
  EXPECT_EQ(seed.code, 1);
  EXPECT_NE(seed.err.find("(--seed differs)"), std::string::npos) << seed.err;
  EXPECT_EQ(files_in(dir / "rpl"), (std::vector<std::string>{"1.xml", "2.xml"}));
}

}  // namespace
}  // namespace csl::sim_runner::testing
