#pragma once
// The JSON form of a signal update, shared by the signals folder's NAME.json and the
// server's POST /api/v1/signals/NAME body (docs/ENGINE.md, "Signals"):
//   {"value": true, "lat": 35.7, "lon": -120.7}
// value (a boolean) is required; lat and lon (numbers, degrees) come together or not at
// all; any other member is an error (a typo would otherwise be ignored).
#include <optional>
#include <string>
#include <string_view>

#include "runtime/core/signals.h"

namespace csl::runtime {

// The update for signal `name` from `source`, or nullopt with `error` (malformed JSON, a
// missing or mistyped member, a coordinate that is not finite or out of range, a name
// that is not a signal name).
std::optional<SignalUpdate> parse_signal_json(std::string_view text, std::string name,
                                              std::string source, std::string& error);

}  // namespace csl::runtime
