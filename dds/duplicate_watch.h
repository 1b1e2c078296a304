#pragma once
// Two vehicle processes with one id over DDS (docs/DDS.md, "One process per vehicle id"):
// each process has an incarnation, sent with its messages, and the process started later
// stops once it has kept hearing the earlier one. In-process (cslrun --sim --fleet) the
// fleet reader refuses duplicate ids; this is the DDS transport's matter only, so the
// protocol (sim/ccs) knows nothing of it.
#include <compare>
#include <cstdint>
#include <map>
#include <optional>

namespace csl::dds {

// Which process of a vehicle id wrote a sample: when it started (wall clock, ns since
// 1970) and a random number drawn then. The lesser started earlier (a tie of start times,
// e.g. clocks of two computers, is broken by the random number).
struct Incarnation {
  std::int64_t start_ns = 0;
  std::uint64_t random = 0;
  auto operator<=>(const Incarnation&) const = default;
};

// This process's incarnation: the wall clock now and a number from std::random_device.
Incarnation start_incarnation();

// The default of cslvehicle's --duplicate-confirm, wall seconds.
inline constexpr double kDefaultDuplicateConfirmSeconds = 0.5;

// What one vehicle process hears of other processes with its id. Times are wall seconds
// of this process's steady clock (every message it counts was received after it started).
//  - An earlier incarnation makes this one stop only once it has been heard over
//    `confirm_seconds` (from its first to its latest message, no silence longer than
//    `forget_seconds` between them): a live process sends every round, while what a dead
//    former self of this process (killed, then restarted) could still deliver late is a
//    burst of samples sent before it died, which spans no time.
//  - A later incarnation heard within `forget_seconds` means this one (which goes on)
//    re-writes its state every round, so that the last sample of its id is its own.
// An incarnation not heard for `forget_seconds` (the lease) is forgotten, so what is kept
// is bounded by the messages of one lease.
class DuplicateWatch {
 public:
  DuplicateWatch(Incarnation self, double confirm_seconds, double forget_seconds)
      : self_(self), confirm_(confirm_seconds), forget_(forget_seconds) {}

  // A message with this vehicle's id, from `other`, received at `now`. Its own are ignored.
  void heard(const Incarnation& other, double now);
  // The earlier incarnation heard over the confirm time and not silent since for
  // `forget_seconds`: this process must stop. The earliest such one.
  [[nodiscard]] std::optional<Incarnation> earlier_alive(double now) const;
  // Whether a later incarnation was heard within `forget_seconds`.
  [[nodiscard]] bool later_heard(double now) const;
  [[nodiscard]] const Incarnation& self() const { return self_; }

 private:
  struct Heard {
    double first = 0, last = 0;
  };
  Incarnation self_;
  double confirm_, forget_;
  std::map<Incarnation, Heard> heard_;
};

}  // namespace csl::dds
