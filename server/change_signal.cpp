#include "server/change_signal.h"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <climits>
#include <ctime>

namespace csl::server {
namespace {

// The futex word is the atomic's object representation (asserted in the header).
std::uint32_t* word(std::atomic<std::uint32_t>& counter) {
  return reinterpret_cast<std::uint32_t*>(&counter);
}

}  // namespace

void ChangeSignal::notify_all() {
  counter_.fetch_add(1, std::memory_order_release);
  ::syscall(SYS_futex, word(counter_), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr, nullptr, 0);
}

void ChangeSignal::wait(std::uint32_t seen, std::chrono::milliseconds timeout) const {
  if (value() != seen) return;
  const auto ms = timeout.count() > 0 ? timeout.count() : 0;
  timespec relative{static_cast<std::time_t>(ms / 1000), static_cast<long>(ms % 1000) * 1000000L};
  // The kernel compares the word with `seen` atomically with going to sleep: a
  // notify_all() after the value() above makes it return at once (EAGAIN).
  ::syscall(SYS_futex, word(counter_), FUTEX_WAIT_PRIVATE, seen, &relative, nullptr, 0);
}

}  // namespace csl::server
