#pragma once
// Numbers as CSL writes and reads them: shortest text that round-trips, and a strict
// parser (the whole text must be a finite decimal number) shared by every front end.
// A decimal too small for a double (1e-400) is rounded to the nearest, 0 or a subnormal,
// as every decimal is; one too large (1e400) is not a number.
#include <optional>
#include <string>
#include <string_view>

namespace csl {

std::string format_number(double value);
std::optional<double> parse_number(std::string_view text);

}  // namespace csl
