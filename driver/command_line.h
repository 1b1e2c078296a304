#pragma once
// What the command lines of cslc, cslrun and cslexp share: the exit codes, the handling
// of CLI11's parse errors, SIGPIPE, and the last line of defence of a main.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string_view>

namespace csl::driver {

// 0: ok (cslc: clean, or warnings only); 1: errors (in the input, or during the run);
// 2: usage (a bad option or argument).
enum ExitCode : int { kExitOk = 0, kExitErrors = 1, kExitUsage = 2 };

// Parses the command line into `app`. nullopt: parsed, go on. Otherwise the run ends with
// the code returned: --help prints on `out` and gives kExitOk; a parse error is printed
// on `err` (with CLI11's "Run with --help") and gives kExitUsage. Every numeric option
// (of the app, its subcommands and option groups) refuses a NaN or an infinity first.
std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv,
                                      std::ostream& out, std::ostream& err);

// The checks of numeric options (every bound is documented with its option). CLI11's own
// Range lets NaN through, and its unsigned conversion takes "-5"; these do not:
// a finite number in [min, max];
CLI::Validator number_in(double min, double max);
// a whole number (decimal digits, no sign) in [min, max].
CLI::Validator whole_number_in(std::uint64_t min, std::uint64_t max);

// Runs a program's whole run (`body`) for its main. An exception escaping it is a bug, but
// the user gets one line on `err` ("PROGRAM: internal error: WHAT") and exit 1, never an
// abort. SIGPIPE is ignored first: a reader that goes away (cslrun ... | head) makes
// writes fail, which ends the output, not the process.
int run_main(std::string_view program, std::ostream& err, const std::function<int()>& body);

}  // namespace csl::driver
