// cslc lsp: the language server (LSP 3.17) over standard input and output (docs/EDITOR.md).
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "driver/cslc/commands.h"
#include "driver/cslc/session.h"
#include "editor/lsp_server.h"

namespace csl::driver {

Command add_lsp_command(CLI::App& parent) {
  auto options = std::make_shared<editor::ServerOptions>();
  auto stdio = std::make_shared<bool>(true);
  CLI::App* app = parent.add_subcommand(
      "lsp", "Run the language server (LSP 3.17 over stdin/stdout) for .csl and CSL .xml files");
  app->add_flag("--stdio", *stdio, "Talk over stdin/stdout (the default and only transport; accepted for editors)");
  app->add_option("--debounce-ms", options->debounce_ms,
                  "Wait this long after the last change before checking a document")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  app->add_option("--analysis-budget", options->analysis_budget,
                  "State budget of the analysis behind the warnings (per component and search)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--analysis-search-max-elements", options->analysis_search_max_elements,
                  "Controllers with more elements get the structural analysis only (no state search)")
      ->capture_default_str();
  app->add_option("--max-document-bytes", options->max_document_bytes,
                  "Documents larger than this are not analysed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_flag("!--no-analysis", options->analysis, "Publish the check diagnostics only, not the analysis warnings");
  return {app, [options, stdio](Session& session) {
            std::ios::sync_with_stdio(false);
            return editor::run_language_server(std::cin, session.out, *options);
          }};
}

}  // namespace csl::driver
