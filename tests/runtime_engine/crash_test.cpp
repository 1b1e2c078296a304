// kill -9 at random moments: a run killed and restarted several times ends in exactly the
// state of a run that was never interrupted (docs/ENGINE.md, "Recovery").
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "runtime/engine/sqlite_db.h"
#include "tests/runtime_engine/child_process.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;

constexpr int kFiles = 60;
constexpr const char* kUntil = "60";  // 241 cycles
constexpr std::int64_t kLastCycle = 240;
// The interrupted run is paced: 50 simulated seconds per wall second, a cycle every 5 ms
// (the whole run 1.2 s). On the simulated clock it ran its 241 cycles in about 0.1 s, and
// on a loaded machine (load 6-8 on 2 cores) a watcher that did not get the CPU for a few
// tens of milliseconds let it run on to the end between two looks at its journal: later
// attempts found the run complete and too few kills were mid-run. Paced, a stall of the
// watcher costs a few cycles, not the run.
constexpr const char* kSpeed = "50";
constexpr auto kCycle = std::chrono::microseconds(5000);  // 0.25 s / 50

std::vector<std::string> args_for(const TempDir& tmp, const std::string& name) {
  return {"--rpl-dir", tmp / (name + "-rpl"), "--out",     tmp / (name + "-out"),
          "--clock",   "simulated",           "--until",   kUntil,
          "--test-ccs", tmp / "ccs.txt",      "--quiet",
          "--no-sync"};
}
// The same run, paced by the wall clock (the cycle times stay k x period).
std::vector<std::string> paced_args_for(const TempDir& tmp, const std::string& name) {
  std::vector<std::string> args = args_for(tmp, name);
  *std::next(std::find(args.begin(), args.end(), "--clock")) = "wall";
  args.insert(args.end(), {"--speed", kSpeed});
  return args;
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
  // cycles); kill k (1 to 6) once the journal shows a randomly chosen cycle of the k-th
  // eighth of the run committed (at least 3 cycles after the attempt's start), plus a
  // random fraction of a cycle period, so kills land in every phase of a cycle (its
  // work, its commit, the wait for the next), and the last leaves at least 30 cycles
  // (150 ms) before the end. (Measured at load 6-9: a kill lands 0-10 cycles after its
  // target.)
  std::mt19937 random(20261213);
  const std::int64_t eighth = (kLastCycle + 1) / 8;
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
  std::vector<std::string> attempts;  // what each attempt saw, for the failure message
  for (int attempt = 0; attempt < 7; ++attempt) {
    const std::int64_t from = committed();
    Child child(CSLRUN_PATH, paced_args_for(tmp, "b"), tmp / "b.log");
    ASSERT_TRUE(child.started());
    std::int64_t target = 0;
    if (attempt == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(random() % 20));
    } else {
      target = std::max<std::int64_t>(from + 3, attempt * eighth + random() % eighth);
      // Bounded by the child's end (a run that got to its end) and a generous deadline
      // (a hung child), not by a count of looks, which load makes long.
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      while (committed() < target && !child.poll() &&
             std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      }
      std::this_thread::sleep_for(std::chrono::microseconds(random() % kCycle.count()));
    }
    child.kill(SIGKILL);
    const int code = child.wait();
    if (code == 128 + SIGKILL) ++killed_mid_run;
    attempts.push_back(fmt::format("attempt {}: from cycle {}, kill after {}, ended at {} with {}",
                                   attempt, from, target, committed(), code));
  }
  ASSERT_EQ(run_program(CSLRUN_PATH, args_for(tmp, "b"), out), 0) << out;
  EXPECT_GE(killed_mid_run, 5) << "the run was too quick to be interrupted:\n"
                               << fmt::format("{}", fmt::join(attempts, "\n"));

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
