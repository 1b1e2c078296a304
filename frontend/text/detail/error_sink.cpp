#include "frontend/text/detail/error_sink.h"

#include <fmt/format.h>

namespace csl::frontend::detail {

void ErrorSink::error(Location location, std::string message) {
  diagnostics_.error(location, std::move(message));
  ++count_;
  if (max_errors_ > 0 && count_ >= max_errors_) {
    diagnostics_.error(location, fmt::format("too many errors ({}); stopping", count_));
    throw ErrorLimitReached{};
  }
}

Location ErrorSink::at(std::size_t line, std::size_t column0) const {
  return Location{file_, static_cast<std::uint32_t>(line), static_cast<std::uint32_t>(column0 + 1)};
}

}  // namespace csl::frontend::detail
