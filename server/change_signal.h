#pragma once
// A broadcast "something changed" that the publisher sends without taking a lock any
// waiter holds: a counter the publisher increments and a futex wake of every thread
// waiting on it (Linux). A waiter reads the counter, checks its condition, then waits
// while the counter still has the value it read, so a change in between is never missed.
// The SSE streams wait on it for new events (snapshot_store.h): with a mutex and a
// condition variable the engine's thread would queue behind hundreds of woken streams
// for the mutex, and behind any stream preempted while holding it.
#include <atomic>
#include <chrono>
#include <cstdint>

namespace csl::server {

class ChangeSignal {
 public:
  [[nodiscard]] std::uint32_t value() const { return counter_.load(std::memory_order_acquire); }
  // Increments the counter and wakes every waiter. Never blocks.
  void notify_all();
  // Returns when the counter differs from `seen`, at `timeout` at the latest, or on a
  // spurious wake-up (callers check their condition again).
  void wait(std::uint32_t seen, std::chrono::milliseconds timeout) const;

 private:
  mutable std::atomic<std::uint32_t> counter_{0};
  static_assert(std::atomic<std::uint32_t>::is_always_lock_free &&
                sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t));
};

}  // namespace csl::server
