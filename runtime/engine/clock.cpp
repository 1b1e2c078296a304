#include "runtime/engine/clock.h"

#include <cmath>
#include <thread>

namespace csl::runtime {

std::int64_t last_cycle_until(double until, double period) {
  if (until < 0 || period <= 0) return -1;
  return static_cast<std::int64_t>(std::floor(until / period * (1 + 1e-9)));
}

WallClock::WallClock(double period, std::int64_t first_cycle)
    : period_(period), first_cycle_(first_cycle), start_(std::chrono::steady_clock::now()) {}

bool WallClock::wait_for_cycle(std::int64_t cycle, const std::atomic<bool>* stop) {
  using namespace std::chrono;
  const auto offset = duration<double>(static_cast<double>(cycle - first_cycle_) * period_);
  const auto due = start_ + duration_cast<steady_clock::duration>(offset);
  // Sleep in short slices so that a stop request (SIGINT) is seen promptly.
  constexpr auto kSlice = milliseconds(50);
  while (true) {
    if (stop != nullptr && stop->load()) return false;
    auto now = steady_clock::now();
    if (now >= due) return true;
    std::this_thread::sleep_for(std::min<steady_clock::duration>(due - now, kSlice));
  }
}

std::unique_ptr<Clock> make_clock(ClockKind kind, double period, std::int64_t first_cycle) {
  switch (kind) {
    case ClockKind::Wall: return std::make_unique<WallClock>(period, first_cycle);
    case ClockKind::Simulated: return std::make_unique<SimulatedClock>();
  }
  return nullptr;
}

}  // namespace csl::runtime
