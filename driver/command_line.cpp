#include "driver/command_line.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>
#include <csignal>
#include <exception>
#include <ostream>
#include <string>

#include "support/numbers.h"

namespace csl::driver {

std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv,
                                      std::ostream& out, std::ostream& err) {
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
