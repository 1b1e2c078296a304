#include "driver/command_line.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <exception>
#include <ostream>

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
