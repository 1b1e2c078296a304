#pragma once
// How the engine hands an immutable value to the server's threads without ever waiting
// for one of them: the engine's thread puts each new value into a one-slot mailbox (an
// atomic pointer exchange: it never blocks and takes no lock), and readers take the newest
// value out of the mailbox under a lock of their own, which the engine never touches. A
// value no reader took before the next put is dropped by that put. Readers never see an
// older value after a newer one. With a lock the engine shared with readers, a reader
// preempted while holding it (hundreds of server threads on two cores, at a lower
// priority) would hold the Publisher cycle up until it ran again. The same mailbox also
// runs the other way: the server's submitters (one at a time) put the authors of the
// patches they are writing, and the engine's thread is the only reader, so the read lock
// is its alone (snapshot_store.h).
#include <atomic>
#include <memory>
#include <mutex>

namespace csl::server {

template <class T>
class Published {
 public:
  Published() = default;
  Published(const Published&) = delete;
  Published& operator=(const Published&) = delete;
  ~Published() { Holder unread(slot_.exchange(nullptr)); }

  // The writer's side (one thread at a time; the engine's, for snapshots).
  void publish(std::shared_ptr<const T> value) {
    auto holder = std::make_unique<std::shared_ptr<const T>>(std::move(value));
    Holder unread(slot_.exchange(holder.release(), std::memory_order_acq_rel));
  }

  // Any thread: the newest value published (null before the first).
  [[nodiscard]] std::shared_ptr<const T> latest() const {
    std::lock_guard lock(read_mutex_);
    if (Holder fresh{slot_.exchange(nullptr, std::memory_order_acq_rel)}) current_ = std::move(*fresh);
    return current_;
  }

 private:
  using Holder = std::unique_ptr<std::shared_ptr<const T>>;
  // Owns the value it points to (taken back into a Holder by every exchange).
  mutable std::atomic<std::shared_ptr<const T>*> slot_{nullptr};
  mutable std::mutex read_mutex_;  // readers only
  mutable std::shared_ptr<const T> current_;
};

}  // namespace csl::server
