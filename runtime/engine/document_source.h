#pragma once
// Parsing, behind two functions, so the engine does not care which front end reads a
// file. RPL files are XML (the paper's N.xml); the initial controller may be XML or the
// text syntax (chosen by csl::frontend from its extension or content).
#include <optional>
#include <string>

#include "frontend/load.h"
#include "ir/ast.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::runtime {

// Adds `text` to `sources` as `name` and parses it as an RPL program (XML). Errors, also
// "this is an MCL document, not an RPL program", go to `diags`.
std::optional<ast::RplProgram> parse_rpl(SourceManager& sources, std::string name,
                                         std::string text, Diagnostics& diags);

// Adds `text` to `sources` as `name` and parses it as an MCL controller.
std::optional<ast::MclDocument> parse_mcl(SourceManager& sources, std::string name,
                                          std::string text, Diagnostics& diags,
                                          const frontend::ReadOptions& limits = {});

// Reads and parses the --initial controller file. `text` is its whole text, which the
// journal keeps so that recovery does not depend on the file staying as it was.
struct LoadedMcl {
  ast::MclDocument document;
  std::string text;
};
std::optional<LoadedMcl> load_mcl_file(SourceManager& sources, const std::string& path,
                                       Diagnostics& diags, const frontend::ReadOptions& limits = {});

}  // namespace csl::runtime
