#include "runtime/engine/cycle_timer.h"

#include <fmt/format.h>

#include <time.h>

#include <algorithm>
#include <bit>
#include <cmath>

namespace csl::runtime {

int CycleTimer::bucket_of(std::uint64_t ns) {
  // Values below kSubBuckets have a bucket each; above, the power of two and the next
  // three bits below the leading one choose the bucket.
  if (ns < kSubBuckets) return static_cast<int>(ns);
  const int exponent = static_cast<int>(std::bit_width(ns)) - 1;  // >= 3
  const int sub = static_cast<int>((ns >> (exponent - 3)) & (kSubBuckets - 1));
  return std::min((exponent - 2) * kSubBuckets + sub, kBuckets - 1);
}

double CycleTimer::upper_bound_seconds(int bucket) {
  if (bucket < kSubBuckets) return static_cast<double>(bucket) * 1e-9;
  const int exponent = bucket / kSubBuckets + 2;
  const int sub = bucket % kSubBuckets;
  // The bucket holds [(8 + sub) << (exponent - 3), (9 + sub) << (exponent - 3)).
  const double upper = std::ldexp(static_cast<double>(kSubBuckets + sub + 1), exponent - 3);
  return upper * 1e-9;
}

void CycleTimer::record(std::chrono::nanoseconds duration) {
  const std::uint64_t ns = duration.count() > 0 ? static_cast<std::uint64_t>(duration.count()) : 0;
  std::uint32_t& slot = counts_[static_cast<std::size_t>(bucket_of(ns))];
  if (slot != UINT32_MAX) ++slot;
  ++count_;
  max_ns_ = std::max(max_ns_, ns);
  total_ns_ += ns;
}

double CycleTimer::quantile(double q) const {
  // The smallest bucket at or below which at least q of the cycles are.
  const auto rank = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count_)));
  std::int64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += counts_[static_cast<std::size_t>(b)];
    if (seen >= std::max<std::int64_t>(rank, 1)) {
      return std::min(upper_bound_seconds(b), static_cast<double>(max_ns_) * 1e-9);
    }
  }
  return static_cast<double>(max_ns_) * 1e-9;
}

CycleTimes CycleTimer::summary() const {
  CycleTimes out;
  out.count = count_;
  if (count_ == 0) return out;
  out.p50 = quantile(0.50);
  out.p99 = quantile(0.99);
  out.max = static_cast<double>(max_ns_) * 1e-9;
  out.total = static_cast<double>(total_ns_) * 1e-9;
  return out;
}

std::chrono::nanoseconds thread_cpu_time() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return std::chrono::nanoseconds{0};
  return std::chrono::seconds{ts.tv_sec} + std::chrono::nanoseconds{ts.tv_nsec};
}

std::string format_cycle_times(const CycleTimes& times) {
  if (times.count == 0) return "cycle time: no cycle ran";
  return fmt::format("cycle time p50 {:.3f} ms, p99 {:.3f} ms, max {:.3f} ms ({} cycles)",
                     times.p50 * 1e3, times.p99 * 1e3, times.max * 1e3, times.count);
}

}  // namespace csl::runtime
