#include "support/numbers.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace csl {

std::string format_number(double value) {
  if (value == 0) return "0";  // also folds -0
  return fmt::format("{}", value);
}

std::optional<double> parse_number(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value,
                                   std::chars_format::general);
  if (end != text.data() + text.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // Too large is an error; too small (1e-400) is a number like any other, rounded to the
    // nearest double: 0 or a subnormal (docs/SYNTAX.md "Numbers"). strtod tells the two
    // apart (from_chars leaves the value unset either way).
    std::string copy(text);
    double rounded = std::strtod(copy.c_str(), nullptr);
    if (!std::isfinite(rounded)) return std::nullopt;
    return rounded == 0 ? 0.0 : rounded;  // -1e-400 is 0, as format_number writes it
  }
  if (ec != std::errc() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace csl
