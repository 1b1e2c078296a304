#include "frontend/xml/node_reader.h"

#include <fmt/format.h>
#include <libxml/entities.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/numbers.h"

namespace csl::frontend::xml_detail {

std::string_view element_name(const xmlNode* node) {
  if (node == nullptr || node->ns != nullptr || node->name == nullptr) return {};
  return reinterpret_cast<const char*>(node->name);
}

std::string tag(const xmlNode* node) { return "<" + qualified_name(node) + ">"; }

std::string quoted(std::string_view value) {
  std::string out = "\"";
  std::size_t count = 0;
  for (char c : value) {
    if (++count > 40) {
      out += "...";
      break;
    }
    auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      out += fmt::format("\\x{:02x}", byte);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

ReadContext::ReadContext(const ParsedXml& parsed, Diagnostics& diagnostics,
                         std::span<const std::string_view> vocabulary)
    : parsed_(parsed),
      diagnostics_(diagnostics),
      errors_before_(diagnostics.error_count()),
      vocabulary_(vocabulary) {}

Location ReadContext::where(const xmlNode* node) const {
  return parsed_.positions.element(node);
}

Location ReadContext::where(const xmlNode* node, std::string_view attribute) const {
  return parsed_.positions.attribute(node, attribute);
}

void ReadContext::error(const xmlNode* node, std::string message) {
  error(node, where(node), std::move(message));
}

void ReadContext::error(const xmlNode* node, Location location, std::string message) {
  reported_.insert(node);
  diagnostics_.error(location, std::move(message));
}

void ReadContext::unexpected_child(const xmlNode* parent, const xmlNode* child,
                                   std::string_view allowed) {
  std::string_view name = element_name(child);
  bool known = !name.empty() &&
               std::find(vocabulary_.begin(), vocabulary_.end(), name) != vocabulary_.end();
  std::string message =
      known ? fmt::format("{} is not allowed in {}; allowed: {}", tag(child), tag(parent), allowed)
            : fmt::format("unknown element {} in {}; allowed: {}", tag(child), tag(parent),
                          allowed);
  error(child, std::move(message));
  reported_.insert(parent);
  skipped_.insert(child);
}

std::size_t ElementChildren::count() const {
  std::size_t n = 0;
  for (auto it = begin(); it != end(); ++it) ++n;
  return n;
}

ElementChildren ReadContext::children(const xmlNode* node) {
  for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
    switch (child->type) {
      case XML_ELEMENT_NODE:
        if (child->ns != nullptr) {
          const char* uri = reinterpret_cast<const char*>(child->ns->href);
          error(child, fmt::format("element {} is in XML namespace '{}'; CSL elements have no "
                                   "namespace",
                                   tag(child), uri != nullptr ? uri : ""));
          reported_.insert(node);
          skipped_.insert(child);
        }
        break;
      case XML_CDATA_SECTION_NODE:
        error(node, where(child).line != 0 ? where(child) : where(node),
              fmt::format("unexpected CDATA section in {}", tag(node)));
        break;
      case XML_TEXT_NODE: {
        std::string_view text =
            child->content != nullptr ? reinterpret_cast<const char*>(child->content) : "";
        std::size_t first = text.find_first_not_of(" \t\r\n");
        if (first != std::string_view::npos) {
          Location at = where(child);
          if (at.line == 0) at = where(node);
          error(node, at, fmt::format("unexpected text {} in {}", quoted(text.substr(first)),
                                      tag(node)));
        }
        break;
      }
      case XML_ENTITY_REF_NODE:
        error(node, where(node),
              fmt::format("entity reference &{}; in {} is not allowed: CSL documents use no "
                          "entities",
                          reinterpret_cast<const char*>(child->name), tag(node)));
        break;
      default:  // comments, processing instructions
        break;
    }
  }
  return ElementChildren(node->children);
}

bool ReadContext::covered(const xmlNode* node) const {
  if (reported_.contains(node)) return true;
  for (const xmlNode* n = node; n != nullptr; n = n->parent) {
    if (skipped_.contains(n)) return true;
  }
  return false;
}

void ReadContext::finish() {
  for (const ValidityError& problem : parsed_.validity_errors) {
    if (problem.node != nullptr && covered(problem.node)) continue;
    Location at = problem.node != nullptr ? where(problem.node)
                                          : Location{parsed_.positions.file(), problem.line, 0};
    diagnostics_.error(at, "not valid against the CSL DTD: " + problem.message);
  }
}

AttributeReader::AttributeReader(ReadContext& context, const xmlNode* node,
                                 std::initializer_list<AttributeSpec> spec)
    : context_(context), node_(node) {
  auto allowed = [&] {
    std::string list;
    for (const AttributeSpec& s : spec) {
      if (!list.empty()) list += ", ";
      list += s.name;
    }
    return list.empty() ? std::string("none") : list;
  };
  auto in_spec = [&](std::string_view name) {
    return std::any_of(spec.begin(), spec.end(),
                       [&](const AttributeSpec& s) { return s.name == name; });
  };
  auto unknown = [&](const std::string& name) {
    context_.error(node_, context_.where(node_, name),
                   fmt::format("unknown attribute '{}' on {}; allowed: {}", name, tag(node_),
                               allowed()));
  };
  for (const xmlNs* ns = node->nsDef; ns != nullptr; ns = ns->next) {
    std::string name = "xmlns";
    if (ns->prefix != nullptr) name += ":" + std::string(reinterpret_cast<const char*>(ns->prefix));
    unknown(name);
  }
  for (const xmlAttr* attribute = node->properties; attribute != nullptr;
       attribute = attribute->next) {
    std::string_view local = reinterpret_cast<const char*>(attribute->name);
    if (attribute->ns != nullptr && attribute->ns->prefix != nullptr) {
      // A prefixed name is never in a spec (spec names have no ':').
      unknown(std::string(reinterpret_cast<const char*>(attribute->ns->prefix)) + ":" +
              std::string(local));
      continue;
    }
    if (!in_spec(local)) {
      unknown(std::string(local));
      continue;
    }
    const xmlNode* text = attribute->children;
    if (text == nullptr) {
      add(local, "");
      continue;
    }
    if (text->type == XML_TEXT_NODE && text->next == nullptr) {
      // The usual case: one text node, whose content is the value.
      add(local, text->content != nullptr ? reinterpret_cast<const char*>(text->content) : "");
      continue;
    }
    bool entities = false;
    for (const xmlNode* part = attribute->children; part != nullptr; part = part->next) {
      if (part->type == XML_ENTITY_REF_NODE && xmlGetPredefinedEntity(part->name) == nullptr) {
        entities = true;
      }
    }
    if (entities) {
      context_.error(node_, context_.where(node_, local),
                     fmt::format("attribute '{}' on {} uses an entity reference: CSL documents "
                                 "use no entities",
                                 local, tag(node_)));
      continue;
    }
    XmlCharPtr value(xmlNodeListGetString(node->doc, attribute->children, 1));
    owned_.emplace_front(value ? reinterpret_cast<const char*>(value.get()) : "");
    add(local, owned_.front());
  }
  for (const AttributeSpec& s : spec) {
    if (s.required && !has(s.name)) {
      bool written = false;  // present but rejected above (entity reference)
      for (const xmlAttr* a = node->properties; a != nullptr; a = a->next) {
        if (s.name == reinterpret_cast<const char*>(a->name)) written = true;
      }
      if (!written) {
        context_.error(node_, fmt::format("{} is missing required attribute '{}'", tag(node_),
                                          s.name));
      }
    }
  }
}

void AttributeReader::add(std::string_view name, std::string_view value) {
  if (count_ < kInline) {
    inline_[count_++] = Value{name, value};
  } else {
    more_.push_back(Value{name, value});
  }
}

bool AttributeReader::has(std::string_view name) const { return view(name).has_value(); }

Location AttributeReader::location(std::string_view name) const {
  return context_.where(node_, name);
}

std::optional<std::string_view> AttributeReader::view(std::string_view name) const {
  for (std::size_t i = 0; i < count_; ++i) {
    if (inline_[i].name == name) return inline_[i].value;
  }
  for (const Value& v : more_) {
    if (v.name == name) return v.value;
  }
  return std::nullopt;
}

std::optional<std::string> AttributeReader::text(std::string_view name) const {
  if (std::optional<std::string_view> value = view(name)) return std::string(*value);
  return std::nullopt;
}

ast::Ref AttributeReader::ref(std::string_view name) const {
  if (std::optional<ast::Ref> r = optional_ref(name)) return *r;
  return ast::Ref{"", context_.where(node_)};
}

std::optional<ast::Ref> AttributeReader::optional_ref(std::string_view name) const {
  std::optional<std::string_view> value = view(name);
  if (!value) return std::nullopt;
  return ast::Ref{std::string(*value), location(name)};
}

std::optional<double> AttributeReader::number(std::string_view name) {
  std::optional<std::string_view> value = view(name);
  if (!value) return std::nullopt;
  std::optional<double> parsed = parse_number(*value);
  if (!parsed) {
    context_.error(node_, location(name),
                   fmt::format("{}={} on {} is not a number", name, quoted(*value), tag(node_)));
  }
  return parsed;
}

std::optional<int> AttributeReader::integer(std::string_view name) {
  std::optional<std::string_view> value = view(name);
  if (!value) return std::nullopt;
  std::optional<double> parsed = parse_number(*value);
  if (!parsed || std::floor(*parsed) != *parsed ||
      std::fabs(*parsed) > std::numeric_limits<int>::max()) {
    context_.error(node_, location(name), fmt::format("{}={} on {} is not an integer", name,
                                                      quoted(*value), tag(node_)));
    return std::nullopt;
  }
  return static_cast<int>(*parsed);
}

void AttributeReader::bad_value(std::string_view name, std::string_view value,
                                std::string_view what, std::string_view expected) {
  context_.error(node_, location(name),
                 fmt::format("{}={} is not {}; expected {}", name, quoted(value), what, expected));
}

}  // namespace csl::frontend::xml_detail
