#pragma once
// External signals (docs/SEMANTICS.md section 10): named booleans, each with the last
// point it was given, set from outside the engine (the signals folder, the server, the
// fleet, a DDS reader) and cleared by them or by the firing of an arc with `clear`.
// Part of the CSL state; every change is journaled with its source and time.
#include <optional>
#include <string>

namespace csl::runtime {

struct GeoPoint {
  double lat = 0;  // degrees, [-90, 90]
  double lon = 0;  // degrees, [-180, 180]
  friend bool operator==(const GeoPoint&, const GeoPoint&) = default;
};

// A signal as the state holds it.
struct SignalValue {
  bool set = false;
  std::optional<GeoPoint> point;  // the last point it was given (kept when it is cleared)
  std::string source;             // who made the last change ("folder", "server:ana", ...)
  double time = 0;                // when (the cycle time of the change)
};

// One change a source asks for. `point` empty: the signal keeps the point it had.
struct SignalUpdate {
  std::string name;
  bool value = false;
  std::optional<GeoPoint> point;
  std::string source;
  // What the source needs to know on a restart that it already delivered this update
  // (the signals folder: the file's identity); journaled, opaque to the engine.
  std::string key;
};

// Why an update cannot be applied, or nullopt: a name that is not a signal name
// (ir/signal_names.h), a latitude or longitude that is not finite or out of range.
std::optional<std::string> signal_update_error(const SignalUpdate& update);

}  // namespace csl::runtime

namespace csl::runtime {

class CslState;

// A change of a signal, as journaled and shown in the history.
struct SignalChange {
  std::string name;
  bool value = false;
  std::optional<GeoPoint> point;  // the point after the change
  std::string source;
  std::string key;
  double time = 0;
  // Made by a firing (an arc with clear): replaying the firing makes it again, so the
  // journal's replay skips it.
  bool by_firing = false;
  // false: an update that changed nothing, journaled all the same (so that a source's
  // key is known on a restart); not shown in the history.
  bool changed = true;
};

// Applies an update that signal_update_error accepted, at time `now`. nullopt when it
// changes nothing (the signal already had that value and point).
std::optional<SignalChange> apply_signal(CslState& state, const SignalUpdate& update, double now);

}  // namespace csl::runtime
