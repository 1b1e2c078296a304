#pragma once
// The local search's time budget (LocalSearchOptions::time_budget_seconds,
// time_budget_cpu; docs/CCS.md, "A time budget").
#include <chrono>
#include <ctime>
#include <limits>

#include "sim/ccs/local_search.h"

namespace csl::ccs::local_search_internal {

// The time budget (LocalSearchOptions::time_budget_seconds): when it started and on which
// clock, the wall clock (steady) or this thread's CPU time.
class Deadline {
 public:
  explicit Deadline(const LocalSearchOptions& options)
      : cpu_(options.time_budget_cpu),
        end_(options.time_budget_seconds > 0 ? now() + options.time_budget_seconds
                                             : std::numeric_limits<double>::infinity()) {}
  [[nodiscard]] bool set() const { return end_ < std::numeric_limits<double>::infinity(); }
  [[nodiscard]] bool passed() const { return set() && now() >= end_; }

 private:
  [[nodiscard]] double now() const {
    if (cpu_) {
      timespec t{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
      return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  bool cpu_;
  double end_;
};

}  // namespace csl::ccs::local_search_internal
