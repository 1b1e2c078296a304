// The engine's per-cycle timer (runtime/engine/cycle_timer.h; docs/ENGINE.md, "Cycle time").
#include "runtime/engine/cycle_timer.h"

#include <gtest/gtest.h>

#include <chrono>

namespace csl::runtime {
namespace {

using std::chrono::microseconds;
using std::chrono::milliseconds;

TEST(CycleTimer, WithoutCyclesEverythingIsZero) {
  const CycleTimes t = CycleTimer{}.summary();
  EXPECT_EQ(t.count, 0);
  EXPECT_EQ(t.p50, 0);
  EXPECT_EQ(t.p99, 0);
  EXPECT_EQ(t.max, 0);
  EXPECT_EQ(format_cycle_times(t), "cycle time: no cycle ran");
}

TEST(CycleTimer, QuantilesAreAtMostNinePercentAboveTheTrueOnesAndNeverBelow) {
  CycleTimer timer;
  // 1, 2, ..., 1000 microseconds: p50 is 500 us, p99 is 990 us.
  for (int i = 1; i <= 1000; ++i) timer.record(microseconds(i));
  const CycleTimes t = timer.summary();
  EXPECT_EQ(t.count, 1000);
  EXPECT_GE(t.p50, 500e-6);
  EXPECT_LE(t.p50, 500e-6 * 1.09);
  EXPECT_GE(t.p99, 990e-6);
  EXPECT_LE(t.p99, 990e-6 * 1.09);
  EXPECT_DOUBLE_EQ(t.max, 1000e-6);
  EXPECT_NEAR(t.total, 500500e-6, 1e-9);
}

TEST(CycleTimer, OneSlowCycleInAHundredIsTheMaximumNotTheP99) {
  CycleTimer timer;
  for (int i = 0; i < 199; ++i) timer.record(microseconds(100));
  timer.record(milliseconds(300));
  const CycleTimes t = timer.summary();
  EXPECT_LE(t.p99, 100e-6 * 1.09);
  EXPECT_DOUBLE_EQ(t.max, 0.3);
  EXPECT_EQ(format_cycle_times(t).find("cycle time p50 0.1"), 0u) << format_cycle_times(t);
}

TEST(CycleTimer, ExtremeDurationsFallIntoTheEndBuckets) {
  CycleTimer timer;
  timer.record(std::chrono::nanoseconds(0));
  timer.record(std::chrono::nanoseconds(-5));
  timer.record(std::chrono::hours(24 * 365));
  const CycleTimes t = timer.summary();
  EXPECT_EQ(t.count, 3);
  EXPECT_EQ(t.p50, 0);
  EXPECT_DOUBLE_EQ(t.max, 365.0 * 24 * 3600);
}

}  // namespace
}  // namespace csl::runtime
