#include "experiment/workload.h"

#include <gtest/gtest.h>

#include <set>

#include "experiment/stats.h"

namespace csl::experiment {
namespace {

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
