// cslc to-promela FILE [-o OUT] [--bound N]: the bounded abstract model of a controller
// as Promela, for spin (docs/ANALYSIS.md, "Cross-check with spin").
#include <CLI/CLI.hpp>

#include <memory>

#include "analysis/model.h"
#include "analysis/promela.h"
#include "driver/cslc/commands.h"
#include "driver/cslc/session.h"
#include "ir/checker.h"

namespace csl::driver {

Command add_to_promela_command(CLI::App& parent) {
  struct Options {
    std::string file;
    std::string output;
    std::uint32_t bound = 2;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "to-promela", "Export the bounded model of an MCL controller for spin (dead transitions, deadlocks)");
  app->add_option("file", options->file, "MCL controller (.xml or .csl)")->required();
  app->add_option("-o,--output", options->output, "Output file (default: standard output)");
  app->add_option("--bound", options->bound, "Token counts above this are merged into 'more'")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  return {app, [options](Session& session) {
            std::optional<ast::Document> document = session.load_checked(options->file);
            if (document && !document->is_mcl()) {
              session.diagnostics.error(document->location(), "'to-promela' exports an MCL controller; this is an RPL program");
            } else if (document) {
              Diagnostics local;
              std::optional<ir::LoadedController> loaded = ir::check_mcl(std::get<ast::MclDocument>(document->body), local, session.read.max_depth);
              if (loaded) {
                analysis::PromelaOptions promela_options;
                promela_options.bound = options->bound;
                write_output(session, options->output,
                             analysis::to_promela(loaded->net, analysis::marking_of(*loaded), promela_options).text);
              } else {
                session.diagnostics.append(local);
              }
            }
            return session.finish();
          }};
}

}  // namespace csl::driver
