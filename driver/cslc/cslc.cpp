#include "driver/cslc/cslc.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <ostream>

#include "driver/cslc/commands.h"
#include "driver/cslc/session.h"
#include "frontend/read_limit_options.h"

namespace csl::driver {

int run_cslc(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
             Interrupt interrupt) {
  CLI::App app{"cslc: check, convert and draw CSL mission controllers (MCL) and patches (RPL); "
               "submit patches to a running engine and follow it",
               "cslc"};
  app.require_subcommand(1);
  std::size_t error_limit = 50;
  app.add_option("--error-limit", error_limit,
                 "Stop listing errors, and apart from them warnings, after N each (0: no limit)")
      ->capture_default_str();
  frontend::ReadOptions read;
  add_read_limit_options(app, read);
  std::vector<Command> commands = {add_check_command(app), add_to_xml_command(app),
                                   add_to_text_command(app), add_dot_command(app),
                                   add_analyze_command(app), add_to_promela_command(app),
                                   add_fmt_command(app), add_lsp_command(app),
                                   add_submit_command(app), add_state_command(app),
                                   add_watch_command(app), add_history_command(app)};
  if (auto code = parse_command_line(app, argc, argv, out, err)) return *code;
  Session session(out, err, error_limit);
  session.read = read;
  session.interrupt = std::move(interrupt);
  session.print.color = (&err == &std::cerr) && ::isatty(STDERR_FILENO) != 0 &&
                        std::getenv("NO_COLOR") == nullptr;
  for (const Command& command : commands) {
    if (command.app->parsed()) return command.run(session);
  }
  return kExitUsage;
}

}  // namespace csl::driver
