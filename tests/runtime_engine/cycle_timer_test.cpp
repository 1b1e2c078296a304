// The engine's per-cycle timer (runtime/engine/cycle_timer.h; docs/ENGINE.md, "Cycle time").
#include "runtime/engine/cycle_timer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <thread>
#include <vector>

namespace csl::runtime {
namespace {

using std::chrono::microseconds;
using std::chrono::milliseconds;
using std::chrono::nanoseconds;

// The true q-quantile of `samples` (nanoseconds) as the timer defines it: the smallest
// sample with at least q of them at or below it.
std::int64_t true_quantile(std::vector<std::int64_t> samples, double q) {
  std::sort(samples.begin(), samples.end());
  const auto rank = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil(q * static_cast<double>(samples.size()))));
  return samples[static_cast<std::size_t>(rank - 1)];
}

// `reported` is never below `exact` and at most 1/128 above it.
void expect_within_a_bucket(double reported_seconds, std::int64_t exact_ns, const char* what) {
  const double exact = static_cast<double>(exact_ns) * 1e-9;
  EXPECT_GE(reported_seconds, exact) << what;
  EXPECT_LE(reported_seconds, exact * (1 + CycleTimer::kRelativeWidth)) << what;
}

TEST(CycleTimer, WithoutCyclesEverythingIsZero) {
  const CycleTimes t = CycleTimer{}.summary();
  EXPECT_EQ(t.count, 0);
  EXPECT_EQ(t.p50, 0);
  EXPECT_EQ(t.p99, 0);
  EXPECT_EQ(t.max, 0);
  EXPECT_TRUE(CycleTimer{}.buckets().empty());
  EXPECT_EQ(format_cycle_times(t), "cycle time: no cycle ran");
}

TEST(CycleTimer, QuantilesAreAtMostOneBucketWidthAboveTheTrueOnesAndNeverBelow) {
  CycleTimer timer;
  // 1, 2, ..., 1000 microseconds: p50 is 500 us, p90 900 us, p99 990 us, p99.9 999 us.
  std::vector<std::int64_t> samples;
  for (int i = 1; i <= 1000; ++i) {
    timer.record(microseconds(i));
    samples.push_back(i * 1000);
  }
  const CycleTimes t = timer.summary();
  EXPECT_EQ(t.count, 1000);
  expect_within_a_bucket(t.p50, 500'000, "p50");
  expect_within_a_bucket(t.p90, 900'000, "p90");
  expect_within_a_bucket(t.p99, 990'000, "p99");
  expect_within_a_bucket(t.p999, 999'000, "p99.9");
  EXPECT_EQ(true_quantile(samples, 0.99), 990'000);
  EXPECT_DOUBLE_EQ(t.max, 1000e-6);
  EXPECT_NEAR(t.total, 500500e-6, 1e-9);
}

TEST(CycleTimer, EveryQuantileOfARandomSampleSetIsWithinOnePercentOfTheSortedSamples) {
  // 20,000 durations spread log-uniformly from 1 us to 1 s (a fixed seed).
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> exponent(3, 9);
  CycleTimer timer;
  std::vector<std::int64_t> samples;
  for (int i = 0; i < 20000; ++i) {
    const auto ns = static_cast<std::int64_t>(std::pow(10.0, exponent(random)));
    timer.record(nanoseconds(ns));
    samples.push_back(ns);
  }
  const CycleTimes t = timer.summary();
  expect_within_a_bucket(t.p50, true_quantile(samples, 0.50), "p50");
  expect_within_a_bucket(t.p90, true_quantile(samples, 0.90), "p90");
  expect_within_a_bucket(t.p99, true_quantile(samples, 0.99), "p99");
  expect_within_a_bucket(t.p999, true_quantile(samples, 0.999), "p99.9");
  EXPECT_DOUBLE_EQ(t.max, static_cast<double>(*std::max_element(samples.begin(), samples.end())) * 1e-9);
}

TEST(CycleTimer, DurationsBelow256NanosecondsAreExact) {
  CycleTimer timer;
  for (int ns = 1; ns <= 200; ++ns) timer.record(nanoseconds(ns));
  const CycleTimes t = timer.summary();
  EXPECT_DOUBLE_EQ(t.p50, 100e-9);
  EXPECT_DOUBLE_EQ(t.p99, 198e-9);
}

TEST(CycleTimer, BucketsAreContiguousAndNoneIsWiderThanItsRelativeWidth) {
  // Every duration falls into the bucket whose largest value is at or above it, and the
  // next duration past a bucket's largest starts the next bucket.
  for (int b = 0; b + 1 < 7424; ++b) {
    const std::uint64_t largest = CycleTimer::largest_in(b);
    ASSERT_EQ(CycleTimer::bucket_of(largest), b) << b;
    ASSERT_EQ(CycleTimer::bucket_of(largest + 1), b + 1) << b;
    const std::uint64_t smallest = b == 0 ? 0 : CycleTimer::largest_in(b - 1) + 1;
    ASSERT_LE(static_cast<double>(largest - smallest),
              static_cast<double>(smallest) * CycleTimer::kRelativeWidth)
        << "bucket " << b << " holds " << smallest << " to " << largest << " ns";
  }
  EXPECT_EQ(CycleTimer::bucket_of(UINT64_MAX), 7423);
}

TEST(CycleTimer, OneSlowCycleInAHundredIsTheMaximumNotTheP99) {
  CycleTimer timer;
  for (int i = 0; i < 199; ++i) timer.record(microseconds(100));
  timer.record(milliseconds(300));
  const CycleTimes t = timer.summary();
  expect_within_a_bucket(t.p99, 100'000, "p99");
  EXPECT_DOUBLE_EQ(t.max, 0.3);
  EXPECT_EQ(format_cycle_times(t).find("cycle time p50 0.1"), 0u) << format_cycle_times(t);
}

TEST(CycleTimer, ExtremeDurationsFallIntoTheEndBuckets) {
  CycleTimer timer;
  timer.record(nanoseconds(0));
  timer.record(nanoseconds(-5));
  timer.record(std::chrono::hours(24 * 365));
  const CycleTimes t = timer.summary();
  EXPECT_EQ(t.count, 3);
  EXPECT_EQ(t.p50, 0);
  EXPECT_DOUBLE_EQ(t.max, 365.0 * 24 * 3600);
}

TEST(CycleTimer, TwoReadingsOfTheBucketsSubtractedAreTheCyclesInBetween) {
  CycleTimer timer;
  for (int i = 0; i < 100; ++i) timer.record(milliseconds(1));
  const auto before = timer.buckets();
  for (int i = 0; i < 50; ++i) timer.record(milliseconds(5));
  timer.record(milliseconds(1));
  std::map<std::uint64_t, std::int64_t> between;
  for (const auto& [largest, n] : timer.buckets()) between[largest] += n;
  for (const auto& [largest, n] : before) between[largest] -= n;
  std::erase_if(between, [](const auto& entry) { return entry.second == 0; });
  ASSERT_EQ(between.size(), 2u);
  EXPECT_EQ(between.begin()->second, 1);
  EXPECT_GE(between.begin()->first, 1'000'000u);
  EXPECT_EQ(std::next(between.begin())->second, 50);
  EXPECT_GE(std::next(between.begin())->first, 5'000'000u);
  EXPECT_LE(std::next(between.begin())->first, 5'000'000u * (1 + CycleTimer::kRelativeWidth));
}

TEST(CycleTimer, ReadsOnAnotherThreadWhileCyclesAreRecordedStayConsistent) {
  CycleTimer timer;
  std::atomic<bool> done{false};
  std::thread reader([&] {
    std::int64_t last = 0;
    while (!done.load()) {
      const CycleTimes t = timer.summary();
      EXPECT_GE(t.count, last);
      EXPECT_LE(t.p99, t.max);
      EXPECT_LE(t.p50, t.p99);
      last = t.count;
    }
  });
  for (int i = 0; i < 20000; ++i) timer.record(microseconds(1 + i % 997));
  done = true;
  reader.join();
  EXPECT_EQ(timer.summary().count, 20000);
}

}  // namespace
}  // namespace csl::runtime
