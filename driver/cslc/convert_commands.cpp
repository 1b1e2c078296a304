// cslc to-xml / to-text / dot FILE [-o OUT]: canonical output of a checked file.
#include <CLI/CLI.hpp>

#include <memory>

#include "driver/cslc/commands.h"
#include "driver/cslc/session.h"
#include "frontend/dot/dot_writer.h"
#include "frontend/text/text_printer.h"
#include "frontend/xml/xml_writer.h"

namespace csl::driver {
namespace {

struct ConvertOptions {
  std::string file;
  std::string output;
};

using Writer = std::string (*)(const ast::Document&);

Command add_convert(CLI::App& parent, const char* name, const char* description, Writer writer) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* app = parent.add_subcommand(name, description);
  app->add_option("file", options->file, "Input file (.xml or .csl; '-' for stdin)")->required();
  app->add_option("-o,--output", options->output, "Output file (default: standard output)");
  return {app, [options, writer](Session& session) {
            if (std::optional<ast::Document> document = session.load_checked(options->file)) {
              write_output(session, options->output, writer(*document));
            }
            return session.finish();
          }};
}

std::string xml(const ast::Document& d) { return frontend::write_xml(d); }
std::string text(const ast::Document& d) { return frontend::write_text(d); }

}  // namespace

Command add_to_xml_command(CLI::App& parent) {
  return add_convert(parent, "to-xml", "Write the canonical XML of a file", &xml);
}

Command add_to_text_command(CLI::App& parent) {
  return add_convert(parent, "to-text", "Write the canonical text syntax of a file", &text);
}

Command add_dot_command(CLI::App& parent) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* app = parent.add_subcommand(
      "dot", "Draw an MCL controller for Graphviz (dot -Tsvg), in the paper's style");
  app->add_option("file", options->file, "MCL file (.xml or .csl)")->required();
  app->add_option("-o,--output", options->output, "Output file (default: standard output)");
  return {app, [options](Session& session) {
            std::optional<ast::Document> document = session.load_checked(options->file);
            if (document && !document->is_mcl()) {
              session.diagnostics.error(document->location(),
                                        "'dot' draws an MCL controller; this is an RPL program");
            } else if (document) {
              write_output(session, options->output,
                           frontend::write_dot(std::get<ast::MclDocument>(document->body)));
            }
            return session.finish();
          }};
}

}  // namespace csl::driver
