#pragma once
// How long the engine's cycles take, always on: one histogram of durations with
// log-linear buckets (HDR-histogram style): one bucket per nanosecond below 256 ns, above
// that 128 buckets per power of two, so no bucket is wider than 1/128 of its lower bound.
// A quantile is reported as the largest duration its bucket holds: never below the true
// value and at most 1/128 (0.78 %) above it, capped by the exact maximum. A fixed 7,424
// counters (29 KiB), one increment per cycle. cslrun prints the summary at the end of a
// run and the operator server serves it (GET /api/v1/metrics; docs/ENGINE.md, "Cycle
// time").
//
// One thread records; any thread may read at the same time, without a lock: the counters
// are atomics the recording thread only stores to, so the engine never waits for a
// reader. A summary read while a cycle is being recorded may count that cycle in some
// of its figures and not yet in others.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace csl::runtime {

struct CycleTimes {
  std::int64_t count = 0;
  double p50 = 0, p90 = 0, p99 = 0, p999 = 0, max = 0;  // seconds; 0 when no cycle ran
  double total = 0;  // seconds, the sum of every cycle's duration
};

// "cycle time p50 0.21 ms, p99 0.35 ms, max 1.20 ms (400 cycles)"
std::string format_cycle_times(const CycleTimes& times);

// The CPU time the calling thread has used (CLOCK_THREAD_CPUTIME_ID). A cycle's CPU time
// beside its wall-clock time tells work from waiting: a cycle whose wall time is far above
// its CPU time was descheduled (other threads or processes had the cores) or blocked.
std::chrono::nanoseconds thread_cpu_time();

class CycleTimer {
 public:
  // A bucket's width relative to its lower bound, at most: the quantiles' precision.
  static constexpr double kRelativeWidth = 1.0 / 128;

  // The recording thread's side.
  void record(std::chrono::nanoseconds duration);

  // Any thread.
  [[nodiscard]] CycleTimes summary() const;
  // The buckets that hold a cycle, in increasing order: {the largest duration the bucket
  // holds in nanoseconds, how many cycles}. Two readings subtracted give the histogram of
  // the cycles in between (bench/server/sse_load.js does, for a load's window).
  [[nodiscard]] std::vector<std::pair<std::uint64_t, std::uint32_t>> buckets() const;

  // The bucket of a duration, and the largest duration a bucket holds (exposed for tests).
  [[nodiscard]] static int bucket_of(std::uint64_t nanoseconds);
  [[nodiscard]] static std::uint64_t largest_in(int bucket);

 private:
  static constexpr int kSubBits = 7;                   // 128 buckets per power of two
  static constexpr int kSubBuckets = 1 << kSubBits;
  static constexpr int kBuckets = (64 - kSubBits + 1) * kSubBuckets;  // 7,424

  std::array<std::atomic<std::uint32_t>, kBuckets> counts_{};
  std::atomic<std::int64_t> count_{0};
  std::atomic<std::uint64_t> max_ns_{0};
  std::atomic<std::uint64_t> total_ns_{0};
};

}  // namespace csl::runtime
