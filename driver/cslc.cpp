#include "driver/cslc.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <ostream>
#include <sstream>

#include "driver/commands.h"
#include "driver/session.h"

namespace csl::driver {

int run_cslc(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"cslc: check, convert and draw CSL mission controllers (MCL) and patches (RPL)",
               "cslc"};
  app.require_subcommand(1);
  std::size_t error_limit = 50;
  app.add_option("--error-limit", error_limit, "Stop listing errors after N (0: no limit)")
      ->capture_default_str();
  std::vector<Command> commands = {add_check_command(app), add_to_xml_command(app),
                                   add_to_text_command(app), add_dot_command(app),
                                   add_analyze_command(app), add_to_promela_command(app),
                                   add_fmt_command(app), add_lsp_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a "success" parse error: print it on stdout and exit 0.
    std::ostringstream message;
    int code = app.exit(e, e.get_exit_code() == 0 ? message : message, message);
    (code == 0 ? out : err) << message.str();
    return code == 0 ? kExitOk : kExitUsage;
  }
  Session session(out, err, error_limit);
  session.print.color = (&err == &std::cerr) && ::isatty(STDERR_FILENO) != 0 &&
                        std::getenv("NO_COLOR") == nullptr;
  for (const Command& command : commands) {
    if (command.app->parsed()) return command.run(session);
  }
  return kExitUsage;
}

}  // namespace csl::driver
