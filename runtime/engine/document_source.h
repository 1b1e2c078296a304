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
// "this is an MCL document, not an RPL program", go to `diags`. max_depth: the run's
// mission depth limit (the reader's nesting limit follows it, frontend/load.h).
std::optional<ast::RplProgram> parse_rpl(SourceManager& sources, std::string name,
                                         std::string text, Diagnostics& diags,
                                         std::size_t max_depth = ir::kDefaultMaxMissionDepth);

// Adds `text` to `sources` as `name` and parses it as an MCL controller.
std::optional<ast::MclDocument> parse_mcl(SourceManager& sources, std::string name,
                                          std::string text, Diagnostics& diags,
                                          const frontend::ReadOptions& limits = {});

}  // namespace csl::runtime
