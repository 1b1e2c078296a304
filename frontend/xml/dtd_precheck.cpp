#include "frontend/xml/dtd_precheck.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <utility>

#include "support/xml_text.h"

namespace csl::frontend::xml_detail {
namespace {

bool same(const xmlChar* a, const xmlChar* b) {
  return a == b || (a != nullptr && b != nullptr &&
                    std::strcmp(reinterpret_cast<const char*>(a), reinterpret_cast<const char*>(b)) == 0);
}

// xmlIsBlankNode's test: only 0x20, 0x9, 0xA, 0xD.
bool blank(const xmlChar* text) { return is_xml_blank(reinterpret_cast<const char*>(text)); }

// The element children of an element-content element, blank text skipped (the caller
// has checked that every other child is a blank text node).
const xmlNode* skip_text(const xmlNode* node) {
  while (node != nullptr && node->type != XML_ELEMENT_NODE) node = node->next;
  return node;
}

// Matches a content model against the children from `at`, greedily. XML content models
// are deterministic, so one symbol of lookahead picks every choice; the match succeeds
// only along a real derivation, so a success is never wrong (a failure sends the caller
// to the real validation).
// starts(c, name) memoized: the tree's names are dictionary pointers, so (content node,
// name pointer) pairs repeat, and the answer for a pair never changes.
class StartsCache {
 public:
  template <typename Compute>
  bool get(const xmlElementContent* c, const xmlChar* name, Compute compute) {
    auto key = reinterpret_cast<std::uintptr_t>(c) * 31 + reinterpret_cast<std::uintptr_t>(name);
    Entry& e = entries_[(key >> 3) % entries_.size()];
    if (e.content != c || e.name != name) e = Entry{c, name, compute()};
    return e.result;
  }

 private:
  struct Entry {
    const xmlElementContent* content = nullptr;
    const xmlChar* name = nullptr;
    bool result = false;
  };
  std::array<Entry, 256> entries_{};
};

class ContentMatcher {
 public:
  ContentMatcher(const xmlNode* first, StartsCache& cache) : at_(skip_text(first)), cache_(cache) {}
  bool matches_all(const xmlElementContent* content) { return match(content) && at_ == nullptr; }

 private:
  static bool starts(const xmlElementContent* c, const xmlChar* name) {
    switch (c->type) {
      case XML_ELEMENT_CONTENT_ELEMENT: return c->prefix == nullptr && same(c->name, name);
      case XML_ELEMENT_CONTENT_SEQ: return starts(c->c1, name) || (nullable(c->c1) && starts(c->c2, name));
      case XML_ELEMENT_CONTENT_OR: return starts(c->c1, name) || starts(c->c2, name);
      default: return false;
    }
  }
  static bool nullable(const xmlElementContent* c) {
    if (c->ocur == XML_ELEMENT_CONTENT_OPT || c->ocur == XML_ELEMENT_CONTENT_MULT) return true;
    switch (c->type) {
      case XML_ELEMENT_CONTENT_SEQ: return nullable(c->c1) && nullable(c->c2);
      case XML_ELEMENT_CONTENT_OR: return nullable(c->c1) || nullable(c->c2);
      default: return false;
    }
  }
  bool next_starts(const xmlElementContent* c) const {
    return at_ != nullptr && cache_.get(c, at_->name, [&] { return starts(c, at_->name); });
  }

  bool match(const xmlElementContent* c) {
    if (c == nullptr || c->type == XML_ELEMENT_CONTENT_PCDATA) return false;
    switch (c->ocur) {
      case XML_ELEMENT_CONTENT_ONCE: return once(c);
      case XML_ELEMENT_CONTENT_OPT: return !next_starts(c) || once(c);
      case XML_ELEMENT_CONTENT_PLUS:
        if (!once(c)) return false;
        [[fallthrough]];
      case XML_ELEMENT_CONTENT_MULT:
        while (next_starts(c)) {
          const xmlNode* before = at_;
          if (!once(c)) return false;
          if (at_ == before) break;
        }
        return true;
    }
    return false;
  }

  bool once(const xmlElementContent* c) {
    switch (c->type) {
      case XML_ELEMENT_CONTENT_ELEMENT:
        if (!next_starts(c)) return false;
        at_ = skip_text(at_->next);
        return true;
      case XML_ELEMENT_CONTENT_SEQ: return match(c->c1) && match(c->c2);
      case XML_ELEMENT_CONTENT_OR:
        if (next_starts(c->c1)) return match(c->c1);
        if (next_starts(c->c2)) return match(c->c2);
        if (nullable(c->c1)) return match(c->c1);
        if (nullable(c->c2)) return match(c->c2);
        return false;
      default: return false;
    }
  }

  const xmlNode* at_;
  StartsCache& cache_;
};

// Element declarations by name; the tree's names come from the document's dictionary,
// so the same name is mostly the same pointer.
class Declarations {
 public:
  explicit Declarations(const xmlDtd* dtd) : dtd_(const_cast<xmlDtd*>(dtd)) {}
  StartsCache starts;
  const xmlElement* find(const xmlChar* name) {
    for (std::size_t i = 0; i < size_; ++i) {
      if (cache_[i].first == name) return cache_[i].second;
    }
    const xmlElement* decl = xmlGetDtdElementDesc(dtd_, name);
    if (size_ < cache_.size()) cache_[size_++] = {name, decl};
    return decl;
  }

 private:
  xmlDtd* dtd_;
  std::array<std::pair<const xmlChar*, const xmlElement*>, 32> cache_{};
  std::size_t size_ = 0;
};

bool plain_declaration(const xmlAttribute* decl) {
  if (decl->prefix != nullptr || same(decl->name, reinterpret_cast<const xmlChar*>("xmlns"))) return false;
  if (decl->def == XML_ATTRIBUTE_FIXED) return false;
  return decl->atype == XML_ATTRIBUTE_CDATA || decl->atype == XML_ATTRIBUTE_ENUMERATION;
}

bool attributes_valid(const xmlNode* element, const xmlElement* decl) {
  for (const xmlAttribute* d = decl->attributes; d != nullptr; d = d->nexth) {
    if (!plain_declaration(d)) return false;
    if (d->def != XML_ATTRIBUTE_REQUIRED) continue;
    bool present = false;
    for (const xmlAttr* a = element->properties; a != nullptr && !present; a = a->next) {
      present = same(a->name, d->name);
    }
    if (!present) return false;
  }
  for (const xmlAttr* a = element->properties; a != nullptr; a = a->next) {
    if (a->ns != nullptr) return false;
    const xmlNode* text = a->children;
    if (text == nullptr || text->type != XML_TEXT_NODE || text->next != nullptr || text->content == nullptr) {
      return false;
    }
    const xmlAttribute* d = decl->attributes;
    while (d != nullptr && !same(d->name, a->name)) d = d->nexth;
    if (d == nullptr) return false;
    if (d->atype == XML_ATTRIBUTE_ENUMERATION) {
      const xmlEnumeration* value = d->tree;
      while (value != nullptr && !same(value->name, text->content)) value = value->next;
      if (value == nullptr) return false;
    }
  }
  return true;
}

bool element_valid(const xmlNode* element, Declarations& declarations) {
  if (element->ns != nullptr || element->nsDef != nullptr) return false;
  const xmlElement* decl = declarations.find(element->name);
  if (decl == nullptr || decl->prefix != nullptr) return false;
  switch (decl->etype) {
    case XML_ELEMENT_TYPE_EMPTY:
      if (element->children != nullptr) return false;
      break;
    case XML_ELEMENT_TYPE_ELEMENT:
      for (const xmlNode* child = element->children; child != nullptr; child = child->next) {
        if (child->type == XML_ELEMENT_NODE) continue;
        if (child->type != XML_TEXT_NODE || child->content == nullptr || !blank(child->content)) return false;
      }
      if (!ContentMatcher(element->children, declarations.starts).matches_all(decl->content)) return false;
      break;
    default:
      return false;  // undeclared, ANY, mixed
  }
  return attributes_valid(element, decl);
}

}  // namespace

bool plainly_valid(const xmlDoc* doc, const xmlDtd* dtd) {
  if (doc == nullptr || dtd == nullptr || doc->intSubset != nullptr || doc->standalone == 1) return false;
  const xmlNode* root = xmlDocGetRootElement(doc);
  if (root == nullptr) return false;
  Declarations declarations(dtd);
  // Iterative walk over the element nodes (text children were checked by their parent).
  const xmlNode* node = root;
  while (node != nullptr) {
    if (!element_valid(node, declarations)) return false;
    const xmlNode* child = skip_text(node->children);
    if (child != nullptr) {
      node = child;
      continue;
    }
    while (node != root && skip_text(node->next) == nullptr) node = node->parent;
    node = node == root ? nullptr : skip_text(node->next);
  }
  return true;
}

}  // namespace csl::frontend::xml_detail
