#include "frontend/xml/signal_xml.h"

#include <array>
#include <string_view>

#include "frontend/xml/node_reader.h"
#include "frontend/xml/xml_document.h"

namespace csl::frontend {
namespace {

constexpr std::string_view kSignalDtd = R"dtd(<!ELEMENT SIGNAL EMPTY>
<!ATTLIST SIGNAL
  value (true | false) #REQUIRED
  lat   CDATA          #IMPLIED
  lon   CDATA          #IMPLIED>
)dtd";
constexpr std::array<std::string_view, 1> kVocabulary = {"SIGNAL"};

std::optional<bool> parse_value(std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  return std::nullopt;
}

}  // namespace

std::optional<SignalDocument> read_signal_xml(const SourceManager& sources, SourceId file,
                                              Diagnostics& diagnostics) {
  using namespace xml_detail;
  std::optional<ParsedXml> parsed = parse_xml(sources, file, kSignalDtd, "<SIGNAL>", diagnostics);
  if (!parsed) return std::nullopt;
  ReadContext context(*parsed, diagnostics, kVocabulary);
  const xmlNode* root = xmlDocGetRootElement(parsed->doc.get());
  if (element_name(root) != "SIGNAL") {
    context.error(root, "the root element " + tag(root) + " is not a signal; expected <SIGNAL>");
    return std::nullopt;
  }
  SignalDocument out;
  AttributeReader attributes(context, root, {{"value", true}, {"lat", false}, {"lon", false}});
  out.value = attributes.choice<bool>("value", parse_value, "a signal value", "one of true, false")
                  .value_or(false);
  out.lat = attributes.number("lat");
  out.lon = attributes.number("lon");
  if (out.lat.has_value() != out.lon.has_value()) {
    context.error(root, "<SIGNAL> gives lat and lon together or neither");
  }
  for (const xmlNode* child : context.children(root)) {
    context.unexpected_child(root, child, "nothing (SIGNAL is empty)");
  }
  context.finish();
  if (context.failed()) return std::nullopt;
  return out;
}

}  // namespace csl::frontend
