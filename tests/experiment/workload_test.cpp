#include "experiment/workload.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "experiment/stats.h"

namespace csl::experiment {
namespace {

// id x y heading (vehicles), then task offset x y (the first batch's arrivals).
const char* const PINNED = R"(uav1 -3661.233559874674 -3635.9296363380281 2.8350668542164517
uav2 -4789.7577158327294 -1491.0188621708053 5.7262314962153757
uav3 -292.47867509767639 -4255.7495992883332 3.5804552320631942
b01-01 12.191902910510036 -4877.4859808622014 -4154.2332648890733
b01-02 13.13416534604813 -2689.5915136737503 4112.6256307071981
b01-03 26.101083959215813 -2678.2035854831811 2008.3142612935899
b01-04 49.185523271887178 3363.3678895676585 905.85007526607842
)";

TEST(Workload, RepeatableAndWithinTheArea) {
  WorkloadOptions o;
  o.seed = 42;
  const Workload a = generate_workload(o);
  const Workload b = generate_workload(o);
  ASSERT_EQ(a.batches.size(), 32u);
  ASSERT_EQ(a.vehicles.size(), 3u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < a.batches.size(); ++i) {
    ASSERT_EQ(a.batches[i].arrivals.size(), b.batches[i].arrivals.size());
    double last = -1;
    for (std::size_t k = 0; k < a.batches[i].arrivals.size(); ++k) {
      const Arrival& x = a.batches[i].arrivals[k];
      EXPECT_EQ(x.point, b.batches[i].arrivals[k].point);
      EXPECT_GE(x.offset, 0);
      EXPECT_LT(x.offset, 60);
      EXPECT_GT(x.offset, last);
      last = x.offset;
      EXPECT_LE(std::abs(x.point.x()), 5000);
      EXPECT_LE(std::abs(x.point.y()), 5000);
      EXPECT_TRUE(ids.insert(x.task).second) << x.task;
    }
  }
  // 0.1 per second for 60 s: about 6 a batch.
  const double mean = static_cast<double>(a.missions()) / 32;
  EXPECT_GT(mean, 4);
  EXPECT_LT(mean, 8);
  o.seed = 43;
  EXPECT_NE(generate_workload(o).vehicles[0].pose.position, a.vehicles[0].pose.position);
}

// The workload is the same whatever the compiler: every draw is a named statement in a
// fixed order (x before y), not an argument of a call, whose evaluation order C++ leaves
// unspecified. Pinned: the vehicles and the first batch of seed 1.
TEST(Workload, FirstBatchOfSeedOneIsPinned) {
  const Workload w = generate_workload({});
  ASSERT_EQ(w.vehicles.size(), 3u);
  std::string got;
  char line[160];
  for (const StartVehicle& v : w.vehicles) {
    std::snprintf(line, sizeof line, "%s %.17g %.17g %.17g\n", v.id.c_str(), v.pose.position.x(),
                  v.pose.position.y(), v.pose.heading);
    got += line;
  }
  for (const Arrival& a : w.batches.at(0).arrivals) {
    std::snprintf(line, sizeof line, "%s %.17g %.17g %.17g\n", a.task.c_str(), a.offset,
                  a.point.x(), a.point.y());
    got += line;
  }
  EXPECT_EQ(got, PINNED);
}

TEST(Workload, MissionPatchIsAnRplAddOfAVisitPointAndItsToken) {
  Arrival a{"visit-b01-01", "b01-01", 1.5, sim::Vec2(100, -200)};
  const std::string text = mission_patch(a, generate_workload({}).frame());
  EXPECT_NE(text.find("<RPL>"), std::string::npos);
  EXPECT_NE(text.find("<MISSION mid=\"visit-b01-01\">"), std::string::npos);
  EXPECT_NE(text.find("<TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\">"), std::string::npos);
  EXPECT_NE(text.find("<TOKEN mid=\"visit-b01-01\" id=\"b01-01\" />"), std::string::npos);
}

TEST(Stats, MeanSampleDeviationAndPercentile) {
  const Summary s = summarise({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_NEAR(s.sd, 2.138089935, 1e-9);  // sample (n - 1)
  EXPECT_DOUBLE_EQ(s.min, 2);
  EXPECT_DOUBLE_EQ(s.max, 9);
  EXPECT_DOUBLE_EQ(s.p95, 9);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0.5), 2);
  EXPECT_EQ(summarise({}).count, 0);
  EXPECT_DOUBLE_EQ(summarise({3}).sd, 0);
}

}  // namespace
}  // namespace csl::experiment
