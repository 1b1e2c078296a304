#include "frontend/xml/xml_reader.h"

#include <fmt/format.h>

#include "frontend/xml/fast_mcl_reader.h"
#include "frontend/xml/mcl_reader.h"
#include "frontend/xml/node_reader.h"
#include "frontend/xml/rpl_reader.h"
#include "frontend/xml/xml_document.h"

namespace csl::frontend {

std::optional<ast::Document> read_xml(const SourceManager& sources, SourceId file,
                                      Diagnostics& diagnostics) {
  return read_xml(sources, file, diagnostics, XmlReadOptions{});
}

std::optional<ast::Document> read_xml(const SourceManager& sources, SourceId file,
                                      Diagnostics& diagnostics, const XmlReadOptions& options) {
  using namespace xml_detail;
  if (options.fast_path) {
    if (std::optional<ast::Document> fast = fast_read_mcl(sources, file, options.limits)) return fast;
  }
  std::optional<ParsedXml> parsed =
      parse_xml(sources, file, csl_dtd(), "<MCL> or <RPL>", diagnostics, options.limits);
  if (!parsed) return std::nullopt;

  ReadContext context(*parsed, diagnostics, kCslVocabulary);
  const xmlNode* root = xmlDocGetRootElement(parsed->doc.get());
  std::string_view name = element_name(root);
  ast::Document document;
  if (name == "MCL") {
    document.body = read_mcl(context, root);
  } else if (name == "RPL") {
    document.body = read_rpl(context, root);
  } else {
    context.error(root, fmt::format("the root element {} is not a CSL document; expected <MCL> "
                                    "(a controller) or <RPL> (a patch program)",
                                    tag(root)));
    return std::nullopt;  // nothing below an unknown root is worth reporting
  }
  context.finish();
  if (context.failed()) return std::nullopt;
  return document;
}

}  // namespace csl::frontend
