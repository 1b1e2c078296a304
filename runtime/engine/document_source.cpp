#include "runtime/engine/document_source.h"

#include "frontend/load.h"

namespace csl::runtime {

std::optional<ast::RplProgram> parse_rpl(SourceManager& sources, std::string name,
                                         std::string text, Diagnostics& diags,
                                         std::size_t max_depth) {
  SourceId id = sources.add(std::move(name), std::move(text));
  frontend::ReadOptions read;
  read.max_depth = max_depth;
  auto document = frontend::parse(sources, id, diags, frontend::Syntax::Xml, read);
  if (!document || diags.has_errors()) return std::nullopt;
  if (document->is_mcl()) {
    diags.error(document->location(),
                "expected an RPL program (<RPL>), found a controller (<MCL>); an RPL file "
                "changes the running controller with ADD_ACTION, DELETE_ACTION and "
                "UPDATE_ACTION");
    return std::nullopt;
  }
  return std::get<ast::RplProgram>(std::move(document->body));
}

std::optional<ast::MclDocument> parse_mcl(SourceManager& sources, std::string name,
                                          std::string text, Diagnostics& diags,
                                          const frontend::ReadOptions& limits) {
  SourceId id = sources.add(name, std::move(text));
  auto document = frontend::parse(sources, id, diags,
                                  frontend::detect_syntax(name, sources.file(id).text()), limits);
  if (!document || diags.has_errors()) return std::nullopt;
  if (!document->is_mcl()) {
    diags.error(document->location(),
                "expected a controller (<MCL>), found an RPL program (<RPL>)");
    return std::nullopt;
  }
  return std::get<ast::MclDocument>(std::move(document->body));
}

}  // namespace csl::runtime
