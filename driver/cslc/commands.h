#pragma once
// The cslc subcommands. Each registers its options on the CLI11 app and, when chosen,
// runs with a Session and returns an exit code.
#include <functional>
#include <memory>
#include <vector>

namespace CLI {
class App;
}

namespace csl::driver {

struct Session;

struct Command {
  CLI::App* app = nullptr;              // the subcommand, owned by the parent app
  std::function<int(Session&)> run;     // called when this subcommand was chosen
};

Command add_check_command(CLI::App& parent);
Command add_to_xml_command(CLI::App& parent);
Command add_to_text_command(CLI::App& parent);
Command add_dot_command(CLI::App& parent);
Command add_analyze_command(CLI::App& parent);     // driver/analyze_command.cpp
Command add_to_promela_command(CLI::App& parent);  // driver/promela_command.cpp
Command add_fmt_command(CLI::App& parent);         // driver/cslc/fmt_command.cpp
Command add_lsp_command(CLI::App& parent);         // driver/cslc/lsp_command.cpp
// The clients of a running engine's operator server (docs/CLIENT.md).
Command add_submit_command(CLI::App& parent);      // driver/cslc/submit_command.cpp
Command add_state_command(CLI::App& parent);       // driver/cslc/state_command.cpp
Command add_history_command(CLI::App& parent);     // driver/cslc/state_command.cpp
Command add_watch_command(CLI::App& parent);       // driver/cslc/watch_command.cpp

}  // namespace csl::driver
