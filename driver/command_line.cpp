#include "driver/command_line.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <exception>
#include <ostream>
#include <string>

#include "support/numbers.h"

namespace csl::driver {

namespace {

// Text that strtod reads as a NaN or an infinity ("nan", "-inf", "infinity", "1e400"):
// CLI11 converts it to a double as it is, and its own checks (PositiveNumber, Range)
// let a NaN through.
bool is_non_finite_number(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && !std::isfinite(value);
}

// Every numeric option of `app` and of its subcommands and groups (CLI11's types FLOAT,
// INT and UINT) refuses a NaN or an infinity: a usage error, exit 2.
void refuse_non_finite_numbers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type.rfind("FLOAT", 0) != 0 && type.rfind("INT", 0) != 0 && type.rfind("UINT", 0) != 0) {
      continue;
    }
    option->check(CLI::Validator(
        [](std::string& text) -> std::string {
          if (!is_non_finite_number(text)) return {};
          return fmt::format("'{}' is not a finite number", text);
        },
        ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    refuse_non_finite_numbers(*sub);
  }
}

}  // namespace

std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv,
                                      std::ostream& out, std::ostream& err) {
  refuse_non_finite_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a "success" parse error: CLI11 prints it on `out`.
    return app.exit(e, out, err) == 0 ? kExitOk : kExitUsage;
  }
  return std::nullopt;
}

CLI::Validator number_in(double min, double max) {
  const std::string range = fmt::format("{} to {}", format_number(min), format_number(max));
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        const std::optional<double> value = parse_number(text);
        if (value && *value >= min && *value <= max) return {};
        return fmt::format("'{}' is not a number from {}", text, range);
      },
      "NUMBER " + range);
}

CLI::Validator whole_number_in(std::uint64_t min, std::uint64_t max) {
  const std::string range = fmt::format("{} to {}", min, max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (!text.empty() && text[0] != '-' && ec == std::errc() && ptr == end && value >= min &&
            value <= max) {
          return {};
        }
        return fmt::format("'{}' is not a whole number from {}", text, range);
      },
      "INT " + range);
}

int run_main(std::string_view program, std::ostream& err, const std::function<int()>& body) {
  std::signal(SIGPIPE, SIG_IGN);
  try {
    return body();
  } catch (const std::exception& e) {
    err << program << ": internal error: " << e.what() << '\n';
  } catch (...) {
    err << program << ": internal error: an unknown exception\n";
  }
  return kExitErrors;
}

}  // namespace csl::driver
