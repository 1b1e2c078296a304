// External signals (docs/SEMANTICS.md section 10).
#include "runtime/core/signals.h"

#include <fmt/format.h>

#include <cmath>

#include "ir/signal_names.h"
#include "runtime/core/state_editor.h"
#include "support/numbers.h"

namespace csl::runtime {

std::optional<std::string> signal_update_error(const SignalUpdate& update) {
  if (!ir::is_signal_name(update.name)) {
    return fmt::format("'{}' is not a signal name (a letter or '_', then letters, digits and '_')",
                       update.name);
  }
  if (update.point) {
    const GeoPoint& p = *update.point;
    if (!std::isfinite(p.lat) || p.lat < -90 || p.lat > 90) {
      return fmt::format("signal '{}': lat {} is not a latitude in [-90, 90]", update.name,
                         format_number(p.lat));
    }
    if (!std::isfinite(p.lon) || p.lon < -180 || p.lon > 180) {
      return fmt::format("signal '{}': lon {} is not a longitude in [-180, 180]", update.name,
                         format_number(p.lon));
    }
  }
  return std::nullopt;
}

std::optional<SignalChange> apply_signal(CslState& state, const SignalUpdate& update, double now) {
  const SignalValue* old = state.signal(update.name);
  SignalValue next;
  next.set = update.value;
  next.point = update.point ? update.point : (old != nullptr ? old->point : std::nullopt);
  next.source = update.source;
  next.time = now;
  // A change is a change of value or point; clearing a signal never set is none.
  if (old != nullptr ? old->set == next.set && old->point == next.point
                     : !next.set && !next.point) {
    return std::nullopt;
  }
  StateEditor editor(state, nullptr);
  editor.set_signal(update.name, next);
  SignalChange change;
  change.name = update.name;
  change.value = next.set;
  change.point = next.point;
  change.source = update.source;
  change.key = update.key;
  change.time = now;
  return change;
}

}  // namespace csl::runtime
