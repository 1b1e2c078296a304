#pragma once
// Numbers as CSL writes and reads them: shortest text that round-trips, and a strict
// parser (the whole text must be a finite decimal number) shared by every front end.
#include <optional>
#include <string>
#include <string_view>

namespace csl {

std::string format_number(double value);
std::optional<double> parse_number(std::string_view text);

}  // namespace csl
