#include "server/convert_route.h"

#include <fmt/format.h>

#include <optional>

#include "frontend/text/text_printer.h"
#include "frontend/xml/xml_writer.h"
#include "ir/checker.h"
#include "server/state_json.h"

namespace csl::server {

ConvertAnswer convert_document(std::string_view body, std::string_view media_type,
                               std::string_view to, const frontend::ReadOptions& read) {
  constexpr const char* kJson = "application/json";
  if (to != "xml" && to != "text") {
    return {400, error_json(fmt::format("to='{}': convert to=xml or to=text", to)), kJson};
  }
  std::optional<frontend::Syntax> syntax;
  if (media_type == "text/plain" || media_type == "text/x-csl") syntax = frontend::Syntax::Text;
  if (media_type == "application/xml" || media_type == "text/xml") syntax = frontend::Syntax::Xml;
  if (!syntax) {
    return {415,
            error_json(fmt::format("Content-Type '{}': send the text syntax as text/plain or "
                                   "text/x-csl, XML as application/xml",
                                   media_type)),
            kJson};
  }
  // The reading and checking `cslc to-xml` and `cslc to-text` do (Session::load_checked).
  SourceManager sources;
  Diagnostics diags;
  const SourceId id = sources.add("document", std::string(body));
  std::optional<ast::Document> document = frontend::parse(sources, id, diags, syntax, read);
  if (document) {
    if (const auto* mcl = std::get_if<ast::MclDocument>(&document->body)) {
      ir::validate_mcl(*mcl, diags, read.max_depth);
    } else {
      ir::check_rpl_standalone(std::get<ast::RplProgram>(document->body), diags, read.max_depth);
    }
  }
  if (!document || diags.has_errors()) {
    return {422, error_json("the document does not parse or check", &diags, id), kJson};
  }
  if (to == "xml") return {200, frontend::write_xml(*document), "application/xml"};
  return {200, frontend::write_text(*document), "text/plain; charset=utf-8"};
}

}  // namespace csl::server
