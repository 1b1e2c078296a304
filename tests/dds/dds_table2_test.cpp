// cslexp table2 --transport dds (docs/EXPERIMENTS.md): the paper's experiment with the
// vehicles as cslvehicle processes over DDS, on a small workload (one batch of 20 s over
// 2 km x 2 km) at --speed 40 so that it takes seconds; its own DDS domain; every process
// is stopped when the run ends (the fleet's destructor), even when the run fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "driver/cslexp/cslexp.h"
#include "driver/cslexp/dds_fleet.h"
#include "experiment/experiment.h"
#include "experiment/report.h"
#include "tests/dds/test_domain.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::experiment {
namespace {

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}


WorkloadOptions small_workload() {
  WorkloadOptions w;
  w.seed = 3;
  w.batches = 1;
  w.side = 2000;
  w.batch_seconds = 20;
  w.probability = 0.25;
  return w;
}

TEST(CslexpDds, Table2WithVehicleProcessesOverDdsDoesEveryMissionAndReportsTheThreeTimes) {
  runtime::testing::TempDir dir;
  driver::DdsFleetOptions fleet;
  fleet.cslfleet = CSLFLEET_PATH;
  fleet.domain = dds::testing::test_domain(9);
  fleet.speed = 40;
  EngineRunOptions o;
  o.external = driver::dds_fleet(fleet);
  o.dir = dir / "run";
  // The batch is done by ~76 s; a run that hangs fails in 15 wall seconds, naming the
  // tasks it left and their state, with fleet.log (whom each vehicle hears, what it
  // flies and has done) and port.log (tasks left todo, with the vehicles' epochs).
  o.max_batch_seconds = 600;
  const Workload workload = generate_workload(small_workload());
  ASSERT_GE(workload.missions(), 2);
  std::string error;
  const std::optional<EngineRun> run = run_engine_experiment(workload, o, error);
  ASSERT_TRUE(run) << error << "\nfleet.log:\n"
                   << read(dir / "run/fleet.log") << "port.log:\n"
                   << read(dir / "run/port.log");
  EXPECT_EQ(run->allocator, "distributed-dds");
  ASSERT_EQ(static_cast<int>(run->missions.size()), workload.missions());
  for (const MissionRecord& m : run->missions) {
    // Assigned (a task may move between vehicles when a later one arrives: each new
    // epoch re-plans, as in-process), and done (read_times: by one vehicle).
    EXPECT_GE(m.assignments, 1) << m.task;
    EXPECT_FALSE(m.agent.empty()) << m.task;
    // Over DDS the vehicles agree in rounds of real messages: never in the cycle that
    // published the task, and within seconds.
    EXPECT_GT(m.allocation_seconds(), 0) << m.task;
    EXPECT_LT(m.allocation_seconds(), 20) << m.task;
    EXPECT_GT(m.flying_seconds(), 0) << m.task;
  }
  ASSERT_EQ(run->tracks.size(), 3u);  // from the Resource_State the vehicles report
  EXPECT_GT(run->tracks.front().samples.size(), 10u);
  const std::string table = format_table2(*run, table2(*run));
  EXPECT_NE(table.find("allocator distributed-dds"), std::string::npos) << table;
  EXPECT_NE(table.find("TSP (2)"), std::string::npos) << table;
}

TEST(CslexpDds, TransportDdsRefusesTheInProcessRunsAndTheSimulatedNetworksLatency) {
  std::ostringstream out, err;
  const char* greedy[] = {"cslexp", "table2", "--transport", "dds", "--allocator", "greedy",
                          "--out", "never-written"};
  EXPECT_EQ(driver::run_cslexp(8, greedy, out, err), 2);
  EXPECT_NE(err.str().find("--allocator greedy is an in-process run"), std::string::npos)
      << err.str();
  const char* latency[] = {"cslexp", "table2", "--transport", "dds", "--latency", "3",
                           "--out", "never-written"};
  EXPECT_EQ(driver::run_cslexp(8, latency, out, err), 2);
  const char* speed[] = {"cslexp", "table2", "--speed", "10", "--out", "never-written"};
  EXPECT_EQ(driver::run_cslexp(6, speed, out, err), 2);
  EXPECT_NE(err.str().find("--speed needs --transport dds"), std::string::npos) << err.str();
  EXPECT_FALSE(std::filesystem::exists("never-written"));
}

}  // namespace
}  // namespace csl::experiment
