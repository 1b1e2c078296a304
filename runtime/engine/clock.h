#pragma once
// The engine's clocks (docs/SEMANTICS.md section 4, "the clock"): cycle k runs at time
// k x period, the first at time 0. Times inside the engine are always these nominal
// cycle times, whichever clock paces the loop, so a run is reproducible from its journal.
//  - SimulatedClock: no waiting; cycles run as fast as the machine goes.
//  - WallClock: live; waits until the wall-clock instant of the cycle's boundary. A
//    cycle that starts late (the machine was busy) is not skipped: the next ones run at
//    once until the loop has caught up.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>

namespace csl::runtime {

inline constexpr double kDefaultPeriod = 0.25;  // seconds: the paper's 4 Hz

// The time of cycle k.
inline double cycle_time(std::int64_t cycle, double period) {
  return static_cast<double>(cycle) * period;
}
// The last cycle whose time is <= until (with a relative tolerance of 1e-9, so that
// "--until 0.3 --period 0.1" includes the cycle at 0.30000000000000004). -1 if none.
std::int64_t last_cycle_until(double until, double period);

class Clock {
 public:
  virtual ~Clock() = default;
  // Returns when cycle `cycle` may start; false if `stop` became true while waiting.
  virtual bool wait_for_cycle(std::int64_t cycle, const std::atomic<bool>* stop) = 0;
  [[nodiscard]] virtual bool is_simulated() const = 0;
};

class SimulatedClock final : public Clock {
 public:
  bool wait_for_cycle(std::int64_t /*cycle*/, const std::atomic<bool>* stop) override {
    return stop == nullptr || !stop->load();
  }
  [[nodiscard]] bool is_simulated() const override { return true; }
};

class WallClock final : public Clock {
 public:
  // `first_cycle` runs now; cycle k at now + (k - first_cycle) x period. A restarted
  // engine passes the cycle it resumes at, so nominal times continue from the journal.
  WallClock(double period, std::int64_t first_cycle);
  bool wait_for_cycle(std::int64_t cycle, const std::atomic<bool>* stop) override;
  [[nodiscard]] bool is_simulated() const override { return false; }

 private:
  double period_;
  std::int64_t first_cycle_;
  std::chrono::steady_clock::time_point start_;
};

enum class ClockKind { Wall, Simulated };
std::unique_ptr<Clock> make_clock(ClockKind kind, double period, std::int64_t first_cycle);

}  // namespace csl::runtime
