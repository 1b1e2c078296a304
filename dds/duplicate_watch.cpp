#include "dds/duplicate_watch.h"

#include <chrono>
#include <iterator>
#include <random>

namespace csl::dds {

Incarnation start_incarnation() {
  std::random_device device;
  const std::uint64_t random = (std::uint64_t{device()} << 32) ^ std::uint64_t{device()};
  const auto since_1970 = std::chrono::system_clock::now().time_since_epoch();
  return Incarnation{std::chrono::duration_cast<std::chrono::nanoseconds>(since_1970).count(),
                     random};
}

void DuplicateWatch::heard(const Incarnation& other, double now) {
  if (other == self_) return;
  for (auto it = heard_.begin(); it != heard_.end();) {
    it = now - it->second.last > forget_ ? heard_.erase(it) : std::next(it);
  }
  auto [it, added] = heard_.try_emplace(other, Heard{now, now});
  if (!added) it->second.last = now;
}

std::optional<Incarnation> DuplicateWatch::earlier_alive(double now) const {
  for (const auto& [incarnation, h] : heard_) {
    if (!(incarnation < self_)) break;  // ordered: the rest are later
    if (now - h.last <= forget_ && h.last - h.first >= confirm_) return incarnation;
  }
  return std::nullopt;
}

bool DuplicateWatch::later_heard(double now) const {
  for (auto it = heard_.upper_bound(self_); it != heard_.end(); ++it) {
    if (now - it->second.last <= forget_) return true;
  }
  return false;
}

}  // namespace csl::dds
