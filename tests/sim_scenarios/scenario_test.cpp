// The paper's scenarios flown by the real engine, fleet and CCS (simulated clock). Every
// assertion reads the journal's task history: status changes with times and agents.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "tests/sim_scenarios/scenario_fixture.h"

namespace csl::sim_runner::testing {
namespace {

using ir::TaskStatus;

std::vector<std::string> fig5(std::vector<std::string> extra, const char* fleet = "two-uavs.xml") {
  std::vector<std::string> args = {"--initial", example("fig5-constrained-concurrency.xml"),
                                   "--fleet", example(std::string("fleets/") + fleet)};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Every travel task created is done, by exactly one done event, by the agent it was last
// assigned to.
void expect_all_done_once(const ScenarioRun& run) {
  std::set<std::string> tasks;
  for (const HistoryEvent& e : run.history) tasks.insert(e.task);
  ASSERT_FALSE(tasks.empty());
  for (const std::string& t : tasks) {
    EXPECT_EQ(run.count(t, TaskStatus::Done), 1) << "task " << t;
    EXPECT_EQ(run.agent_of(t, TaskStatus::Done), run.agent_of(t, TaskStatus::Assigned)) << t;
  }
}

TEST(SimScenario, Fig5BorderTasksFlownInParallelThenOneTaskEachInMissions2And3) {
  for (const char* ccs : {"distributed", "centralised"}) {
    ScenarioRun run = run_sim_scenario("fig5", fig5({"--until", "done", "--ccs", ccs}));
    ASSERT_EQ(run.code, 0) << run.err;
    const std::string a1 = run.agent_of("1", TaskStatus::Assigned);
    const std::string a2 = run.agent_of("2", TaskStatus::Assigned);
    EXPECT_NE(a1, a2) << ccs;
    const double done1 = *run.when("1", TaskStatus::Done), done2 = *run.when("2", TaskStatus::Done);
    // At the same time: each was assigned before the other was done.
    EXPECT_LT(*run.when("1", TaskStatus::Assigned), done2);
    EXPECT_LT(*run.when("2", TaskStatus::Assigned), done1);
    // The transition fired only after both were done: tasks 3 and 4 were created then.
    ASSERT_EQ(run.of("3").front().mission, "2");
    ASSERT_EQ(run.of("4").front().mission, "3");
    EXPECT_EQ(run.of("3").front().cause, "firing");
    EXPECT_GE(run.of("3").front().time, std::max(done1, done2));
    EXPECT_GE(run.of("4").front().time, std::max(done1, done2));
    expect_all_done_once(run);
    EXPECT_TRUE(std::filesystem::exists(run.dir / "out/tracks.kml"));
    EXPECT_TRUE(std::filesystem::exists(run.dir / "out/summary.txt"));
  }
}

std::vector<std::string> fig6(const char* fleet, const char* until) {
  return {"--initial", example("fig6-repeated-script.xml"), "--fleet",
          example(std::string("fleets/") + fleet), "--until", until};
}

TEST(SimScenario, Fig6OneVehicleSweepsTheAreasOneAfterTheOther) {
  ScenarioRun run = run_sim_scenario("fig6-one", fig6("one-uav.xml", "700"));
  ASSERT_EQ(run.code, 0) << run.err;
  // New tasks in both areas every 300 s.
  EXPECT_EQ(run.of("3").front().time, 300);
  EXPECT_EQ(run.of("4").front().time, 300);
  EXPECT_EQ(run.of("5").front().time, 600);
  EXPECT_EQ(run.of("6").front().time, 600);
  EXPECT_EQ(run.of("3").front().mission, "Area1");
  EXPECT_EQ(run.of("4").front().mission, "Area2");
  // One vehicle did the first two, one after the other.
  ASSERT_TRUE(run.when("1", TaskStatus::Done) && run.when("2", TaskStatus::Done));
  EXPECT_EQ(run.agent_of("1", TaskStatus::Done), "uav1");
  EXPECT_EQ(run.agent_of("2", TaskStatus::Done), "uav1");
  EXPECT_NE(*run.when("1", TaskStatus::Done), *run.when("2", TaskStatus::Done));
}

TEST(SimScenario, Fig6TwoVehiclesSweepTheAreasInParallel) {
  ScenarioRun one = run_sim_scenario("fig6-one-b", fig6("one-uav.xml", "700"));
  ScenarioRun two = run_sim_scenario("fig6-two", fig6("two-uavs.xml", "700"));
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_NE(two.agent_of("1", TaskStatus::Assigned), two.agent_of("2", TaskStatus::Assigned));
  const double two_last =
      std::max(*two.when("1", TaskStatus::Done), *two.when("2", TaskStatus::Done));
  const double one_last =
      std::max(*one.when("1", TaskStatus::Done), *one.when("2", TaskStatus::Done));
  EXPECT_LT(two_last, one_last);
  // The second round is flown in parallel too.
  EXPECT_NE(two.agent_of("3", TaskStatus::Assigned), two.agent_of("4", TaskStatus::Assigned));
}

TEST(SimScenario, Fig8PatchCancelsThePatrolAndTheUpdatedVisitKeepsItsTaskAndVehicle) {
  ScenarioRun run = run_sim_scenario(
      "fig8", {"--fleet", example("fleets/one-uav.xml"), "--until", "done", "--patch",
               "0:" + example("fig8/1.xml"), "--patch", "120:" + example("fig8/2.xml"),
               "--patch", "140:" + example("fig8/3.xml")});
  ASSERT_EQ(run.code, 0) << run.err;
  // The patrol ran (assigned to the vehicle) until the patch cancelled it.
  EXPECT_EQ(run.of("1").front().mission, "Patrol");
  EXPECT_EQ(run.agent_of("1", TaskStatus::Assigned), "uav1");
  ASSERT_TRUE(run.when("1", TaskStatus::Cancelled));
  EXPECT_GE(*run.when("1", TaskStatus::Cancelled), 120);
  // The visit point: assigned once, to the same vehicle, never back to todo, done after
  // the update was applied (140 s and one cycle).
  EXPECT_EQ(run.of("2").front().mission, "Look");
  EXPECT_EQ(run.count("2", TaskStatus::Assigned), 1);
  EXPECT_EQ(run.count("2", TaskStatus::Todo), 1);  // its creation only
  EXPECT_EQ(run.agent_of("2", TaskStatus::Done), "uav1");
  EXPECT_GT(*run.when("2", TaskStatus::Done), 140.25);
  EXPECT_EQ(run.of("3").size(), 0u);  // the update created no task
}

TEST(SimScenario, VehicleRemovedMidFlightItsTaskReturnsToTodoAndAnotherVehicleDoesIt) {
  // Plan consensus (the default), the paper's greedy consensus, the central CCS.
  for (const std::string ccs : {"distributed", "distributed --allocator greedy", "centralised"}) {
    std::vector<std::string> args = {"--until", "done", "--vehicle-leaves", "60:uav2", "--ccs",
                                     ccs.substr(0, ccs.find(' '))};
    if (ccs.find("greedy") != std::string::npos) {
      args.push_back("--allocator");
      args.push_back("greedy");
    }
    ScenarioRun run = run_sim_scenario("leave", fig5(args));
    ASSERT_EQ(run.code, 0) << run.err;
    // uav2's border task went back to todo after 60 s, then uav1 did it.
    const std::string lost = run.agent_of("1", TaskStatus::Assigned) == "uav1" ? "2" : "1";
    const auto events = run.of(lost);
    std::vector<std::pair<TaskStatus, std::string>> moves;
    for (const HistoryEvent& e : events) moves.emplace_back(e.to, e.agent);
    ASSERT_GE(moves.size(), 5u) << ccs;
    EXPECT_EQ(moves[1], std::pair(TaskStatus::Assigned, std::string("uav2"))) << ccs;
    EXPECT_EQ(moves[2].first, TaskStatus::Todo) << ccs;
    EXPECT_GT(events[2].time, 60) << ccs;
    EXPECT_EQ(run.agent_of(lost, TaskStatus::Done), "uav1") << ccs;
    for (const HistoryEvent& e : run.history) {
      if (e.to == TaskStatus::Done) {
        EXPECT_EQ(e.agent, "uav1") << e.task;
      }
    }
    expect_all_done_once(run);
  }
}

TEST(SimScenario, MessageLossOf30PercentStillConvergesAndEveryTaskIsDoneOnce) {
  for (const char* seed : {"1", "2", "3"}) {
    ScenarioRun run = run_sim_scenario("loss", fig5({"--until", "done", "--loss", "0.3", "--seed", seed},
                                            "three-uavs.xml"));
    ASSERT_EQ(run.code, 0) << run.err;
    expect_all_done_once(run);
    EXPECT_FALSE(run.of("3").empty()) << seed;  // the transition fired: missions 2 and 3
    EXPECT_FALSE(run.of("4").empty()) << seed;
  }
}

TEST(SimScenario, AVehicleThatJoinsStartsBidding) {
  ScenarioRun run = run_sim_scenario(
      "join", {"--initial", example("fig5-constrained-concurrency.xml"), "--fleet",
               example("fleets/one-uav.xml"), "--until", "done", "--vehicle-joins",
               "1:uav9:35.6970:-120.7950:90"});
  ASSERT_EQ(run.code, 0) << run.err;
  std::set<std::string> agents;
  for (const HistoryEvent& e : run.history) {
    if (e.to == TaskStatus::Done) agents.insert(e.agent);
  }
  EXPECT_TRUE(agents.contains("uav9"));
  expect_all_done_once(run);
}

}  // namespace
}  // namespace csl::sim_runner::testing
