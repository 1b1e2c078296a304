#pragma once
// What the engine accepts of a signal sample (rt/csl/signal, docs/DDS.md "Signals"), the
// same checks as the signals folder's and the server's (runtime/core/signals.h,
// signal_update_error) plus the bounds of the two strings a DDS sample may make as long
// as it likes. Shared by the engine's reader (signal_reader.h) and `cslfleet signal`, so
// that the tool refuses what the engine would refuse.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "dds/codec.h"
#include "runtime/core/signals.h"

namespace csl::dds {

// The longest name (the server's route takes no longer a name either) and source.
inline constexpr std::size_t kMaxSignalNameBytes = 256;
inline constexpr std::size_t kMaxSignalSourceBytes = 64;

// A source: at most kMaxSignalSourceBytes of letters, digits, '_', '-' and '.' (a vehicle
// id, a detector's name), or empty.
[[nodiscard]] bool is_signal_source(std::string_view source);

// Why the engine refuses the sample, or nullopt: a name that is too long or not a signal
// name, a source that is not one, a latitude or longitude that is not finite or out of
// range.
std::optional<std::string> signal_wire_error(const SignalWire& signal);

// The update the sample asks for, from source "dds" (no source given) or "dds:SOURCE".
runtime::SignalUpdate signal_update_of(const SignalWire& signal);

}  // namespace csl::dds
