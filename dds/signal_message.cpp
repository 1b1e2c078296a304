#include "dds/signal_message.h"

#include <fmt/format.h>

#include <algorithm>

namespace csl::dds {
namespace {

// At most 40 bytes of `text` for a message, control characters as '?'.
std::string quoted(std::string_view text) {
  std::string out(text.substr(0, 40));
  std::replace_if(out.begin(), out.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }, '?');
  return text.size() > 40 ? out + "..." : out;
}

}  // namespace

bool is_signal_source(std::string_view source) {
  return source.size() <= kMaxSignalSourceBytes &&
         std::all_of(source.begin(), source.end(), [](char c) {
           return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '_' || c == '-' || c == '.';
         });
}

std::optional<std::string> signal_wire_error(const SignalWire& signal) {
  if (signal.name.size() > kMaxSignalNameBytes) {
    return fmt::format("the name '{}' is longer than {} bytes", quoted(signal.name),
                       kMaxSignalNameBytes);
  }
  if (!is_signal_source(signal.source)) {
    return fmt::format("signal '{}': the source '{}' is not at most {} letters, digits, '_', "
                       "'-' and '.'",
                       quoted(signal.name), quoted(signal.source), kMaxSignalSourceBytes);
  }
  // The name, the point: the folder's and the server's check.
  return runtime::signal_update_error(signal_update_of(signal));
}

runtime::SignalUpdate signal_update_of(const SignalWire& signal) {
  runtime::SignalUpdate update;
  update.name = signal.name;
  update.value = signal.value;
  update.point = signal.point;
  update.source = signal.source.empty() ? "dds" : "dds:" + signal.source;
  return update;
}

}  // namespace csl::dds
