#pragma once
// How long the engine's cycles take, always on: one histogram of wall-clock durations
// with logarithmic buckets (8 per power of two, so a quantile is within 9 % of the
// true one, reported as its bucket's upper bound, never below it), a fixed 4 KiB, one
// increment per cycle. cslrun prints the summary at the end of a run and the operator
// server serves it (GET /api/v1/metrics; docs/ENGINE.md, "Cycle time").
#include <array>
#include <chrono>
#include <cstdint>
#include <string>

namespace csl::runtime {

struct CycleTimes {
  std::int64_t count = 0;
  double p50 = 0, p99 = 0, max = 0;  // seconds; 0 when no cycle ran
  double total = 0;                  // seconds, the sum of every cycle's duration
};

// "cycle time p50 0.21 ms, p99 0.35 ms, max 1.20 ms (400 cycles)"
std::string format_cycle_times(const CycleTimes& times);

// The CPU time the calling thread has used (CLOCK_THREAD_CPUTIME_ID). A cycle's CPU time
// beside its wall-clock time tells work from waiting: a cycle whose wall time is far above
// its CPU time was descheduled (other threads or processes had the cores) or blocked.
std::chrono::nanoseconds thread_cpu_time();

class CycleTimer {
 public:
  void record(std::chrono::nanoseconds duration);
  [[nodiscard]] CycleTimes summary() const;

 private:
  static constexpr int kSubBuckets = 8;  // per power of two
  static constexpr int kBuckets = 64 * kSubBuckets;
  [[nodiscard]] static int bucket_of(std::uint64_t nanoseconds);
  [[nodiscard]] static double upper_bound_seconds(int bucket);
  [[nodiscard]] double quantile(double q) const;

  std::array<std::uint32_t, kBuckets> counts_{};
  std::int64_t count_ = 0;
  std::uint64_t max_ns_ = 0;
  std::uint64_t total_ns_ = 0;
};

}  // namespace csl::runtime
