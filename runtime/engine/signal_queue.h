#pragma once
// A signal source other threads push into (the server's POST /api/v1/signals/NAME):
// push() from any thread, poll() from the engine's. (The DDS reader, dds/signal_reader.h,
// needs no queue of its own: its DDS reader's history is one.)
#include <cstddef>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "runtime/engine/signal_source.h"

namespace csl::runtime {

class SignalQueue final : public SignalSource {
 public:
  // `max_pending`: updates waiting for the next cycle; a push beyond it is refused (the
  // caller answers "busy"), so a client cannot grow the engine's memory without bound.
  explicit SignalQueue(std::string name, std::size_t max_pending = 1000)
      : name_(std::move(name)), max_pending_(max_pending) {}

  [[nodiscard]] std::string name() const override { return name_; }
  // false when max_pending updates are waiting already.
  bool push(SignalUpdate update) {
    std::lock_guard lock(mutex_);
    if (pending_.size() >= max_pending_) return false;
    pending_.push_back(std::move(update));
    return true;
  }
  std::vector<SignalUpdate> poll(double now) override {
    (void)now;
    std::lock_guard lock(mutex_);
    return std::exchange(pending_, {});
  }

 private:
  std::string name_;
  std::size_t max_pending_;
  std::mutex mutex_;
  std::vector<SignalUpdate> pending_;
};

}  // namespace csl::runtime
