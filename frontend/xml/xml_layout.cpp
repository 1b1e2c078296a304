#include "frontend/xml/xml_layout.h"

#include <string_view>

#include "frontend/xml/dtd.h"
#include "frontend/xml/libxml_ptr.h"
#include "frontend/xml/xml_document.h"
#include "frontend/xml/xml_emitter.h"
#include "support/xml_text.h"

namespace csl::frontend {
namespace {

std::string_view chars(const xmlChar* text) {
  return text != nullptr ? std::string_view(reinterpret_cast<const char*>(text)) : std::string_view();
}


std::string qualified(const xmlNode* node) {
  std::string name;
  if (node->ns != nullptr && node->ns->prefix != nullptr) name = std::string(chars(node->ns->prefix)) + ":";
  return name + std::string(chars(node->name));
}

class Layout {
 public:
  explicit Layout(xmlDoc* doc) : doc_(doc) {}

  std::string run() {
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    for (xmlNode* child = doc_->children; child != nullptr; child = child->next) node(child, 0);
    return std::move(out_);
  }

 private:
  void indent(int depth) { out_.append(static_cast<std::size_t>(depth) * 2, ' '); }

  // The children that are written: blank text between elements is layout, not content.
  static bool written(const xmlNode* child) {
    return !(child->type == XML_TEXT_NODE && is_xml_blank(chars(child->content)));
  }

  void node(xmlNode* n, int depth) {
    switch (n->type) {
      case XML_ELEMENT_NODE: element(n, depth); return;
      case XML_COMMENT_NODE:
        indent(depth);
        out_ += "<!--" + std::string(chars(n->content)) + "-->\n";
        return;
      case XML_PI_NODE:
        indent(depth);
        out_ += "<?" + std::string(chars(n->name));
        if (!chars(n->content).empty()) out_ += " " + std::string(chars(n->content));
        out_ += "?>\n";
        return;
      case XML_CDATA_SECTION_NODE:
        indent(depth);
        out_ += "<![CDATA[" + std::string(chars(n->content)) + "]]>\n";
        return;
      case XML_TEXT_NODE:
        if (written(n)) {
          indent(depth);
          out_ += escape_xml_text(chars(n->content)) + "\n";
        }
        return;
      case XML_DTD_NODE: {
        // The DOCTYPE as libxml2 writes it (with its internal subset, if any).
        xmlBuffer* buffer = xmlBufferCreate();
        if (buffer == nullptr) return;
        xmlNodeDump(buffer, doc_, n, 0, 0);
        out_ += std::string(chars(xmlBufferContent(buffer))) + "\n";
        xmlBufferFree(buffer);
        return;
      }
      default: return;  // entity declarations and the like: refused by the reader already
    }
  }

  void element(xmlNode* n, int depth) {
    indent(depth);
    const std::string name = qualified(n);
    out_ += "<" + name;
    for (xmlNs* ns = n->nsDef; ns != nullptr; ns = ns->next) {
      out_ += ns->prefix != nullptr ? " xmlns:" + std::string(chars(ns->prefix)) : std::string(" xmlns");
      out_ += "=\"" + xml_detail::escape_attribute(chars(ns->href)) + "\"";
    }
    for (xmlAttr* a = n->properties; a != nullptr; a = a->next) {
      xml_detail::XmlCharPtr value(xmlNodeGetContent(reinterpret_cast<xmlNode*>(a)));
      out_ += " " + qualified(reinterpret_cast<xmlNode*>(a)) + "=\"" + xml_detail::escape_attribute(chars(value.get())) +
              "\"";
    }
    bool any = false;
    bool only_text = true;
    for (xmlNode* child = n->children; child != nullptr; child = child->next) {
      if (!written(child)) continue;
      any = true;
      only_text = only_text && child->type == XML_TEXT_NODE;
    }
    if (!any) {
      out_ += "/>\n";
      return;
    }
    if (only_text) {
      // Text content is content: written as it is, on the element's line.
      out_ += ">";
      for (xmlNode* child = n->children; child != nullptr; child = child->next) {
        out_ += escape_xml_text(chars(child->content));
      }
      out_ += "</" + name + ">\n";
      return;
    }
    out_ += ">\n";
    for (xmlNode* child = n->children; child != nullptr; child = child->next) node(child, depth + 1);
    indent(depth);
    out_ += "</" + name + ">\n";
  }

  xmlDoc* doc_;
  std::string out_;
};

}  // namespace

std::optional<std::string> layout_xml(const SourceManager& sources, SourceId file, Diagnostics& diagnostics) {
  // The reader's own safe parse (no network, no entities, bounded); validity errors are
  // the checker's business, not the layout's.
  std::optional<xml_detail::ParsedXml> parsed =
      xml_detail::parse_xml(sources, file, csl_dtd(), "<MCL> or <RPL>", diagnostics);
  if (!parsed) return std::nullopt;
  return Layout(parsed->doc.get()).run();
}

}  // namespace csl::frontend
