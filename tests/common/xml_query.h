#pragma once
// Tests that look inside the XML a writer produced (SVG figures, KML): parse it with
// libxml2 and count elements, instead of comparing text prefixes.
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <memory>
#include <string>

namespace csl::test {

struct XmlDocDeleter {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using XmlDoc = std::unique_ptr<xmlDoc, XmlDocDeleter>;

// Null when the text is not well-formed XML. `name` only labels libxml2's messages.
inline XmlDoc parse_xml(const std::string& text, const char* name) {
  return XmlDoc(xmlReadMemory(text.data(), static_cast<int>(text.size()), name, nullptr,
                              XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
}

// The elements called `name` among `node`, its siblings after it, and their descendants.
inline int count_elements(xmlNode* node, const char* name) {
  int n = 0;
  for (xmlNode* c = node; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && xmlStrcmp(c->name, reinterpret_cast<const xmlChar*>(name)) == 0) ++n;
    n += count_elements(c->children, name);
  }
  return n;
}

}  // namespace csl::test
