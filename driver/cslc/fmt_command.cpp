// cslc fmt [--check] FILE...: rewrite each file in its canonical layout, comments kept
// (docs/EDITOR.md). '-' reads standard input and writes standard output.
#include <CLI/CLI.hpp>

#include <memory>
#include <ostream>

#include "driver/cslc/commands.h"
#include "driver/cslc/session.h"
#include "editor/format.h"
#include "frontend/load.h"

namespace csl::driver {

Command add_fmt_command(CLI::App& parent) {
  struct Options {
    std::vector<std::string> files;
    bool check = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "fmt", "Rewrite MCL/RPL files (XML or text) in their canonical layout, keeping comments");
  app->add_option("files", options->files, "Files to format in place (.xml or .csl; '-': stdin to stdout)")
      ->required();
  app->add_flag("--check", options->check,
                "Change nothing; list the files that would change and exit 1 if there are any");
  return {app, [options](Session& session) {
            bool would_change = false;
            for (const std::string& path : options->files) {
              std::optional<SourceId> id = frontend::read_source(session.sources, path, session.diagnostics);
              if (!id) continue;
              std::optional<std::string> formatted = editor::format_source(session.sources, *id, session.diagnostics);
              if (!formatted) continue;
              const bool changed = *formatted != session.sources.file(*id).text();
              if (path == "-") {
                if (options->check) {
                  if (changed) session.out << "-\n";
                } else {
                  session.out << *formatted;
                }
              } else if (changed && options->check) {
                session.out << path << '\n';
              } else if (changed) {
                write_output(session, path, *formatted);
              }
              would_change = would_change || (changed && options->check);
            }
            const int code = session.finish();
            return code != kExitOk ? code : would_change ? kExitErrors : kExitOk;
          }};
}

}  // namespace csl::driver
