#include "server/event_id.h"

#include <fmt/format.h>

#include <charconv>

#include "server/users.h"

namespace csl::server {

std::string new_event_epoch() { return random_token().substr(0, 8); }

std::string format_event_id(std::string_view epoch, std::int64_t number) {
  return fmt::format("{}-{}", epoch, number);
}

std::optional<std::int64_t> parse_event_id(std::string_view epoch, std::string_view text) {
  if (text.size() <= epoch.size() + 1 || !text.starts_with(epoch) || text[epoch.size()] != '-') {
    return std::nullopt;
  }
  const std::string_view digits = text.substr(epoch.size() + 1);
  std::int64_t number = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
  if (ec != std::errc() || end != digits.data() + digits.size() || number < 0) return std::nullopt;
  return number;
}

}  // namespace csl::server
