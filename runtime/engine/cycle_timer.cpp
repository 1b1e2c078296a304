#include "runtime/engine/cycle_timer.h"

#include <fmt/format.h>

#include <time.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace csl::runtime {
namespace {

constexpr auto kRelaxed = std::memory_order_relaxed;

}  // namespace

int CycleTimer::bucket_of(std::uint64_t ns) {
  // Below 2 x kSubBuckets a bucket per nanosecond; above, the power of two and the
  // kSubBits bits below the leading one choose the bucket (so bucket = ns up to 255).
  if (ns < 2 * kSubBuckets) return static_cast<int>(ns);
  const int exponent = static_cast<int>(std::bit_width(ns)) - 1;  // >= kSubBits + 1
  const int sub = static_cast<int>((ns >> (exponent - kSubBits)) & (kSubBuckets - 1));
  return (exponent - kSubBits + 1) * kSubBuckets + sub;
}

std::uint64_t CycleTimer::largest_in(int bucket) {
  if (bucket < 2 * kSubBuckets) return static_cast<std::uint64_t>(bucket);
  const int exponent = bucket / kSubBuckets + kSubBits - 1;
  const auto sub = static_cast<std::uint64_t>(bucket % kSubBuckets);
  // The bucket holds [(128 + sub) << shift, (129 + sub) << shift).
  const int shift = exponent - kSubBits;
  if (exponent == 63 && sub == kSubBuckets - 1) return std::numeric_limits<std::uint64_t>::max();
  return ((kSubBuckets + sub + 1) << shift) - 1;
}

void CycleTimer::record(std::chrono::nanoseconds duration) {
  const std::uint64_t ns = duration.count() > 0 ? static_cast<std::uint64_t>(duration.count()) : 0;
  // One thread stores; readers only load, so a load and a store suffice (no locked
  // read-modify-write on the engine's thread). The maximum and the total are stored
  // before the bucket (release): a reader that sees the bucket (acquire) sees them too.
  if (ns > max_ns_.load(kRelaxed)) max_ns_.store(ns, kRelaxed);
  total_ns_.store(total_ns_.load(kRelaxed) + ns, kRelaxed);
  std::atomic<std::uint32_t>& slot = counts_[static_cast<std::size_t>(bucket_of(ns))];
  const std::uint32_t n = slot.load(kRelaxed);
  if (n != UINT32_MAX) slot.store(n + 1, std::memory_order_release);
  count_.store(count_.load(kRelaxed) + 1, std::memory_order_release);
}

std::vector<std::pair<std::uint64_t, std::uint32_t>> CycleTimer::buckets() const {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> out;
  for (int b = 0; b < kBuckets; ++b) {
    const std::uint32_t n = counts_[static_cast<std::size_t>(b)].load(std::memory_order_acquire);
    if (n != 0) out.emplace_back(largest_in(b), n);
  }
  return out;
}

CycleTimes CycleTimer::summary() const {
  // The buckets first: the maximum and total read after them are at least those of the
  // cycles they counted.
  const auto seen = buckets();
  CycleTimes out;
  out.count = count_.load(std::memory_order_acquire);
  const std::uint64_t max_ns = max_ns_.load(kRelaxed);
  out.max = static_cast<double>(max_ns) * 1e-9;
  out.total = static_cast<double>(total_ns_.load(kRelaxed)) * 1e-9;
  std::int64_t in_buckets = 0;
  for (const auto& [largest, n] : seen) in_buckets += n;
  if (out.count == 0 || in_buckets == 0) return CycleTimes{};
  const auto quantile = [&](double q) {
    // The smallest bucket at or below which at least q of the cycles are.
    const auto rank = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::ceil(q * static_cast<double>(in_buckets))));
    std::int64_t below = 0;
    for (const auto& [largest, n] : seen) {
      below += n;
      if (below >= rank) return static_cast<double>(std::min(largest, max_ns)) * 1e-9;
    }
    return out.max;
  };
  out.p50 = quantile(0.50);
  out.p90 = quantile(0.90);
  out.p99 = quantile(0.99);
  out.p999 = quantile(0.999);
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
