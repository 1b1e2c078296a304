// A reduced experiment (3 batches) through the engine and the simulated fleet: the
// structure of the outputs and the invariants of the measurement.
#include "experiment/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "driver/cslexp/cslexp.h"
#include "experiment/engine_run.h"
#include "experiment/quality.h"

namespace csl::experiment {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("csl-experiment-" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(EngineRun, EveryMissionCompletesAndItsTimesAddUp) {
  WorkloadOptions w;
  w.seed = 7;
  w.batches = 3;
  const Workload workload = generate_workload(w);
  for (RunKind kind : {RunKind::Distributed, RunKind::Greedy, RunKind::Improved}) {
    EngineRunOptions o;
    o.kind = kind;
    o.dir = fresh_dir("run-" + run_name(kind)).string();
    std::string error;
    const std::optional<EngineRun> run = run_engine_experiment(workload, o, error);
    ASSERT_TRUE(run) << error;
    ASSERT_EQ(static_cast<int>(run->missions.size()), workload.missions());
    ASSERT_EQ(run->batches.size(), 3u);
    std::set<int> patches;
    for (const MissionRecord& m : run->missions) {
      EXPECT_GE(m.csl_seconds(), 0) << m.task;
      EXPECT_LT(m.csl_seconds(), 10) << m.task;  // one file a cycle: a short queue at most
      EXPECT_GE(m.allocation_seconds(), 0) << m.task;
      EXPECT_GT(m.flying_seconds(), 0) << m.task;
      EXPECT_NEAR(m.csl_seconds() + m.allocation_seconds() + m.flying_seconds(),
                  m.total_seconds(), 1e-9);
      EXPECT_FALSE(m.agent.empty());
      EXPECT_GE(m.assignments, 1);
      EXPECT_TRUE(patches.insert(m.patch).second);
      const BatchRecord& b = run->batches[static_cast<std::size_t>(m.batch)];
      EXPECT_GE(m.submitted, b.start);
      EXPECT_LE(m.done, b.end);
    }
    for (std::size_t i = 1; i < run->batches.size(); ++i) {
      EXPECT_GE(run->batches[i].start, run->batches[i - 1].end);  // one batch after another
    }
    EXPECT_EQ(run->tracks.size(), 3u);
    // Every patch went through the RPL folder as N.xml.
    for (int n = 1; n <= workload.missions(); ++n) {
      EXPECT_TRUE(fs::exists(fs::path(o.dir) / "rpl" / (std::to_string(n) + ".xml")));
    }
  }
}

TEST(Experiment, WritesTheTableTheCsvAndTheFigures) {
  ExperimentOptions o;
  o.workload.seed = 2;
  o.workload.batches = 3;
  o.out_dir = fresh_dir("out").string();
  o.headings = 8;
  std::string error;
  const std::optional<ExperimentResult> r = run_experiment(o, error);
  ASSERT_TRUE(r) << error;
  for (const char* name : {"report.txt", "missions.csv", "batches.csv", "quality.csv",
                           "figure13-trajectories.svg", "figure14-breakdown.svg"}) {
    EXPECT_TRUE(fs::exists(fs::path(o.out_dir) / name)) << name;
  }
  EXPECT_NE(r->report.find("TABLE II"), std::string::npos);
  EXPECT_NE(r->report.find("CSL (1)"), std::string::npos);
  EXPECT_NE(r->report.find("3.59"), std::string::npos);  // the paper's figures beside ours
  EXPECT_NE(r->report.find("ALLOCATION QUALITY"), std::string::npos);
  const std::string missions = read(fs::path(o.out_dir) / "missions.csv");
  const auto lines = std::count(missions.begin(), missions.end(), '\n');
  EXPECT_EQ(lines, 1 + 3 * generate_workload(o.workload).missions());  // three runs
  const std::string quality = read(fs::path(o.out_dir) / "quality.csv");
  EXPECT_EQ(std::count(quality.begin(), quality.end(), '\n'), 1 + 3);
  for (const char* svg : {"figure13-trajectories.svg", "figure14-breakdown.svg"}) {
    const std::string text = read(fs::path(o.out_dir) / svg);
    EXPECT_EQ(text.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u) << svg;
    EXPECT_NE(text.find("</svg>"), std::string::npos) << svg;
  }
}

TEST(Cslexp, UsageAndQualityOnly) {
  std::ostringstream out, err;
  const char* bad[] = {"cslexp", "table2", "--allocator", "magic", "--out", "x"};
  EXPECT_EQ(driver::run_cslexp(6, bad, out, err), 2);
  const char* none[] = {"cslexp"};
  EXPECT_EQ(driver::run_cslexp(1, none, out, err), 2);
  const std::string dir = fresh_dir("quality").string();
  const char* quality[] = {"cslexp", "quality", "--batches", "2", "--headings", "4",
                           "--out", dir.c_str(), "--quiet"};
  EXPECT_EQ(driver::run_cslexp(9, quality, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("improved / fleet-model optimum"), std::string::npos);
}

}  // namespace
}  // namespace csl::experiment
