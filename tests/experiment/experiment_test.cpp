// A reduced experiment (3 batches) through the engine and the simulated fleet: the
// structure of the outputs and the invariants of the measurement.
#include "experiment/experiment.h"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "driver/cslexp/cslexp.h"
#include "experiment/engine_run.h"
#include "experiment/quality.h"
#include "sim/fleet/task_executor.h"
#include "tests/common/temp_dir.h"
#include "tests/common/xml_query.h"

namespace csl::experiment {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const VehicleTrack* track_of(const EngineRun& run, const std::string& vehicle) {
  for (const VehicleTrack& t : run.tracks) {
    if (t.vehicle == vehicle) return &t;
  }
  return nullptr;
}

// The nearest the track came to `point` between two times, and where it was at `from`
// (the sample nearest that time).
struct Approach {
  double nearest = std::numeric_limits<double>::infinity();
  double start_distance = std::numeric_limits<double>::infinity();
};
Approach approach(const VehicleTrack& track, double from, double to, const sim::Vec2& point) {
  Approach a;
  double start_gap = std::numeric_limits<double>::infinity();
  for (const TrackSample& s : track.samples) {
    const double d = (s.position - point).norm();
    if (std::abs(s.time - from) < start_gap) {
      start_gap = std::abs(s.time - from);
      a.start_distance = d;
    }
    if (s.time >= from - 1 && s.time <= to + 1) a.nearest = std::min(a.nearest, d);
  }
  return a;
}

TEST(EngineRun, EveryMissionIsFlownToItsPointByTheVehicleThatDidIt) {
  WorkloadOptions w;
  w.seed = 7;
  w.batches = 3;
  const Workload workload = generate_workload(w);
  std::map<std::string, sim::Vec2> points;  // task id -> its visit point (local frame)
  for (const Batch& b : workload.batches) {
    for (const Arrival& a : b.arrivals) points.emplace(a.task, a.point);
  }
  // Track samples are one a second: a vehicle moves this far between two.
  const double sample_gap = w.speed * 1.0;
  for (RunKind kind : {RunKind::Distributed, RunKind::Greedy, RunKind::Improved}) {
    EngineRunOptions o;
    o.kind = kind;
    const test::TempDir tmp("csl-experiment-run");
    o.dir = tmp / "run";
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
      // The vehicle that did the task came within the acceptance radius of its point
      // between the assignment and done, and no faster than it can fly from where it
      // was when the task was assigned.
      const VehicleTrack* track = track_of(*run, m.agent);
      ASSERT_NE(track, nullptr) << m.task << " done by an unknown vehicle '" << m.agent << "'";
      ASSERT_EQ(points.count(m.task), 1u) << m.task;
      const Approach a = approach(*track, m.assigned, m.done, points.at(m.task));
      EXPECT_LE(a.nearest, sim::kDefaultAcceptanceRadius + sample_gap) << m.task;
      EXPECT_GE(m.flying_seconds() * w.speed + sim::kDefaultAcceptanceRadius + sample_gap, a.start_distance)
          << m.task;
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

struct Svg {
  test::XmlDoc doc;  // null when the text is not well-formed XML
};
Svg parse_svg(const std::string& text) { return Svg{test::parse_xml(text, "figure.svg")}; }

// The content of every <text> element, in document order.
std::vector<std::string> texts(xmlNode* node) {
  std::vector<std::string> out;
  for (xmlNode* c = node; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && xmlStrcmp(c->name, reinterpret_cast<const xmlChar*>("text")) == 0) {
      xmlChar* content = xmlNodeGetContent(c);
      out.emplace_back(reinterpret_cast<const char*>(content));
      xmlFree(content);
    }
    std::vector<std::string> inner = texts(c->children);
    out.insert(out.end(), inner.begin(), inner.end());
  }
  return out;
}

TEST(EngineRun, ABatchNotDoneInTimeIsAnErrorNamingEachTaskLeftAndItsState) {
  WorkloadOptions w;
  w.seed = 7;
  w.batches = 1;
  const Workload workload = generate_workload(w);
  ASSERT_GT(workload.batches.front().arrivals.size(), 1u);
  EngineRunOptions o;
  o.kind = RunKind::Greedy;
  const test::TempDir tmp("csl-experiment-timeout");
  o.dir = tmp / "run";
  // 2 s: the first mission arrives at its offset and is assigned, none is flown yet.
  o.max_batch_seconds = workload.batches.front().arrivals.front().offset + 2;
  std::string error;
  EXPECT_FALSE(run_engine_experiment(workload, o, error));
  EXPECT_NE(error.find("batch 1 not done after"), std::string::npos) << error;
  const std::string& first = workload.batches.front().arrivals.front().task;
  EXPECT_NE(error.find(first + " assigned to uav"), std::string::npos) << error;
  EXPECT_NE(error.find("missions not submitted"), std::string::npos) << error;
}

TEST(Experiment, WritesTheTableTheCsvAndTheFigures) {
  ExperimentOptions o;
  o.workload.seed = 2;
  o.workload.batches = 3;
  const test::TempDir tmp("csl-experiment-out");
  o.out_dir = tmp / "out";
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
  EXPECT_NE(r->report.find("distributed / exact Dubins (H=8)"), std::string::npos);
  // What re-checks every ratio from outside: one line per visit point and per vehicle and
  // batch, with the speed and the turn radius.
  const std::string points = read(fs::path(o.out_dir) / "points.csv");
  EXPECT_EQ(points.substr(0, points.find('\n')), "seed,batch,task,lat,lon,x_m,y_m");
  EXPECT_EQ(std::count(points.begin(), points.end(), '\n'),
            1 + generate_workload(o.workload).missions());
  const std::string starts = read(fs::path(o.out_dir) / "starts.csv");
  EXPECT_EQ(starts.substr(0, starts.find('\n')),
            "seed,batch,vehicle,lat,lon,x_m,y_m,heading_rad,yaw_deg,speed_m_s,turn_radius_m");
  EXPECT_EQ(std::count(starts.begin(), starts.end(), '\n'), 1 + 3 * o.workload.vehicles);
  EXPECT_NE(starts.find(",20,100\n"), std::string::npos);  // speed, turn radius

  // Figure 13: per vehicle its flown track and its optimal route (two polylines) and its
  // start (a triangle), one circle per visit point, a legend entry per vehicle.
  const Svg trajectories = parse_svg(read(fs::path(o.out_dir) / "figure13-trajectories.svg"));
  ASSERT_NE(trajectories.doc, nullptr);
  xmlNode* root = xmlDocGetRootElement(trajectories.doc.get());
  ASSERT_STREQ(reinterpret_cast<const char*>(root->name), "svg");
  ASSERT_NE(root->ns, nullptr);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->ns->href), "http://www.w3.org/2000/svg");
  EXPECT_EQ(test::count_elements(root, "polyline"), 2 * o.workload.vehicles);
  EXPECT_EQ(test::count_elements(root, "polygon"), o.workload.vehicles);
  EXPECT_GE(test::count_elements(root, "circle"), 1);
  const std::vector<std::string> labels = texts(root);
  for (const char* legend : {"uav1 flown (Dubins)", "uav2 point-mass optimum", "east (km)"}) {
    EXPECT_NE(std::find(labels.begin(), labels.end(), legend), labels.end()) << legend;
  }

  // Figure 14: a bar of three parts for the paper and for each of the three runs.
  const Svg breakdown = parse_svg(read(fs::path(o.out_dir) / "figure14-breakdown.svg"));
  ASSERT_NE(breakdown.doc, nullptr);
  root = xmlDocGetRootElement(breakdown.doc.get());
  ASSERT_STREQ(reinterpret_cast<const char*>(root->name), "svg");
  EXPECT_EQ(test::count_elements(root, "rect"), 1 + 4 * 3 + 3);  // background, 4 bars, 3 legend keys
  const std::vector<std::string> bars = texts(root);
  for (const char* label : {"paper (HIL, internet)", "this run, distributed", "this run, greedy",
                            "this run, improved"}) {
    EXPECT_NE(std::find(bars.begin(), bars.end(), label), bars.end()) << label;
  }
}

TEST(Cslexp, UsageAndQualityOnly) {
  std::ostringstream out, err;
  const char* bad[] = {"cslexp", "table2", "--allocator", "magic", "--out", "x"};
  EXPECT_EQ(driver::run_cslexp(6, bad, out, err), 2);
  const char* none[] = {"cslexp"};
  EXPECT_EQ(driver::run_cslexp(1, none, out, err), 2);
  const test::TempDir tmp("csl-experiment-quality");
  const std::string dir = tmp / "out";
  const char* quality[] = {"cslexp", "quality", "--batches", "2", "--headings", "4",
                           "--out", dir.c_str(), "--quiet"};
  EXPECT_EQ(driver::run_cslexp(9, quality, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("improved / fleet-model optimum"), std::string::npos);
}

}  // namespace
}  // namespace csl::experiment
