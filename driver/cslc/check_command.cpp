// cslc check FILE...: parse and check each file, report every problem.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <memory>
#include <ostream>

#include "driver/cslc/commands.h"
#include "driver/cslc/session.h"
#include "ir/ast_dump.h"

namespace csl::driver {
namespace {

struct Counts {
  int missions = 0, transitions = 0, input_arcs = 0, output_arcs = 0, tokens = 0, tasks = 0;
  void add(const std::vector<ast::Element>& elements) {
    for (const ast::Element& e : elements) {
      switch (e.kind()) {
        case ir::ElementKind::Mission:
          ++missions;
          add(std::get<ast::Mission>(e.node).children);
          break;
        case ir::ElementKind::Transition: ++transitions; break;
        case ir::ElementKind::InputArc: ++input_arcs; break;
        case ir::ElementKind::OutputArc: ++output_arcs; break;
        case ir::ElementKind::Token: ++tokens; break;
        case ir::ElementKind::Task: ++tasks; break;
      }
    }
  }
};

std::string plural(int n, std::string_view word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

std::string describe(const ast::Document& document) {
  if (const auto* rpl = std::get_if<ast::RplProgram>(&document.body)) {
    return fmt::format("RPL program, {}", plural(static_cast<int>(rpl->commands.size()), "command"));
  }
  Counts c;
  c.add(std::get<ast::MclDocument>(document.body).elements);
  return fmt::format("MCL controller, {}, {}, {}, {}, {}, {}", plural(c.missions, "mission"),
                     plural(c.transitions, "transition"), plural(c.input_arcs, "input arc"),
                     plural(c.output_arcs, "output arc"), plural(c.tokens, "token"),
                     plural(c.tasks, "task") + " without token");
}

}  // namespace

Command add_check_command(CLI::App& parent) {
  struct Options {
    std::vector<std::string> files;
    bool dump_ir = false;
    bool quiet = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "check", "Parse and check MCL/RPL files (XML or text); report every problem found");
  app->add_option("files", options->files, "Files to check (.xml or .csl; '-' for stdin)")
      ->required();
  app->add_flag("--dump-ir", options->dump_ir, "Print the document IR of each valid file");
  app->add_flag("-q,--quiet", options->quiet, "Print only diagnostics");
  return {app, [options](Session& session) {
            for (const std::string& path : options->files) {
              std::optional<ast::Document> document = session.load_checked(path);
              if (!document) continue;
              if (options->dump_ir) session.out << ast::dump(*document);
              if (!options->quiet) session.out << path << ": ok: " << describe(*document) << '\n';
            }
            return session.finish();
          }};
}

}  // namespace csl::driver
