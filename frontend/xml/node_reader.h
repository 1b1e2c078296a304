#pragma once
// Internal: what every converter from a libxml2 tree to CSL data needs. ReadContext
// locates nodes, reports located errors and remembers which elements it has reported,
// so that the DTD's (less clear) message for the same element is not repeated; the
// DTD's messages about anything else are reported at the end. AttributeReader checks an
// element's attributes against the vocabulary (unknown, missing, entity references) and
// converts values (text, references, numbers, enumerations).
#include <array>
#include <cstddef>
#include <forward_list>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "frontend/xml/xml_document.h"
#include "ir/ast.h"
#include "support/diagnostics.h"

namespace csl::frontend::xml_detail {

// The element children of a node (namespaced ones, reported by ReadContext::children,
// left out), in document order: a view over the tree, no copy.
class ElementChildren {
 public:
  class iterator {
   public:
    using value_type = const xmlNode*;
    using difference_type = std::ptrdiff_t;
    explicit iterator(const xmlNode* node = nullptr) : node_(skip(node)) {}
    const xmlNode* operator*() const { return node_; }
    iterator& operator++() {
      node_ = skip(node_->next);
      return *this;
    }
    friend bool operator==(const iterator&, const iterator&) = default;

   private:
    static const xmlNode* skip(const xmlNode* node) {
      while (node != nullptr && (node->type != XML_ELEMENT_NODE || node->ns != nullptr)) {
        node = node->next;
      }
      return node;
    }
    const xmlNode* node_;
  };
  explicit ElementChildren(const xmlNode* first) : first_(first) {}
  [[nodiscard]] iterator begin() const { return iterator(first_); }
  [[nodiscard]] iterator end() const { return iterator(); }
  [[nodiscard]] std::size_t count() const;

 private:
  const xmlNode* first_;
};

class ReadContext {
 public:
  // vocabulary: every element name of the document type, to tell a misplaced element
  // from an unknown one.
  ReadContext(const ParsedXml& parsed, Diagnostics& diagnostics,
              std::span<const std::string_view> vocabulary);

  [[nodiscard]] Location where(const xmlNode* node) const;
  [[nodiscard]] Location where(const xmlNode* node, std::string_view attribute) const;

  // Reports an error about `node` (at `location`, default the node's).
  void error(const xmlNode* node, std::string message);
  void error(const xmlNode* node, Location location, std::string message);
  // Marks `node` as reported about (its DTD errors are covered by another message).
  void covers(const xmlNode* node) { reported_.insert(node); }
  // Reports a child that may not appear in `parent`; allowed: the names that may.
  void unexpected_child(const xmlNode* parent, const xmlNode* child, std::string_view allowed);

  // The element children of `node`, in order. Reports (at once, before the caller reads
  // any child) namespaced elements, text other than white space, CDATA sections and
  // entity references; comments and processing instructions are ignored.
  ElementChildren children(const xmlNode* node);

  // Reports the DTD validity errors on elements nothing else was reported about.
  void finish();
  [[nodiscard]] bool failed() const { return diagnostics_.error_count() > errors_before_; }
  [[nodiscard]] Diagnostics& diagnostics() { return diagnostics_; }

 private:
  [[nodiscard]] bool covered(const xmlNode* node) const;

  const ParsedXml& parsed_;
  Diagnostics& diagnostics_;
  std::size_t errors_before_;
  std::span<const std::string_view> vocabulary_;
  std::unordered_set<const xmlNode*> reported_;  // elements with an error of ours
  std::unordered_set<const xmlNode*> skipped_;   // subtrees not read (unknown elements)
};

// The local name of an element ("" for a namespaced one, which CSL never has).
std::string_view element_name(const xmlNode* node);
// "<NAME>" for messages.
std::string tag(const xmlNode* node);
// A value quoted for a message: at most 40 characters, control characters escaped.
std::string quoted(std::string_view value);

struct AttributeSpec {
  std::string_view name;
  bool required = false;
};

class AttributeReader {
 public:
  AttributeReader(ReadContext& context, const xmlNode* node,
                  std::initializer_list<AttributeSpec> spec);

  [[nodiscard]] bool has(std::string_view name) const;
  [[nodiscard]] Location location(std::string_view name) const;
  // Absent: nullopt (a missing required attribute was reported already).
  [[nodiscard]] std::optional<std::string> text(std::string_view name) const;
  // The same without a copy; valid while the reader and the tree live.
  [[nodiscard]] std::optional<std::string_view> view(std::string_view name) const;
  // Absent: an empty Ref at the element's location.
  [[nodiscard]] ast::Ref ref(std::string_view name) const;
  [[nodiscard]] std::optional<ast::Ref> optional_ref(std::string_view name) const;
  // Reports a value that is not a number (csl::parse_number).
  std::optional<double> number(std::string_view name);
  // Reports a value that is not an integer.
  std::optional<int> integer(std::string_view name);
  // An enumeration: parse returns nullopt for a value that is not one; what names the
  // kind of value, expected lists the words ("one of todo, assigned, done, cancelled").
  template <typename T>
  std::optional<T> choice(std::string_view name, std::optional<T> (*parse)(std::string_view),
                          std::string_view what, std::string_view expected) {
    std::optional<std::string_view> value = view(name);
    if (!value) return std::nullopt;
    std::optional<T> parsed = parse(*value);
    if (!parsed) bad_value(name, *value, what, expected);
    return parsed;
  }

 private:
  void bad_value(std::string_view name, std::string_view value, std::string_view what,
                 std::string_view expected);

  struct Value {
    std::string_view name;   // libxml2's (dictionary) string
    std::string_view value;  // the attribute's text node, or an entry of owned_
  };
  void add(std::string_view name, std::string_view value);

  ReadContext& context_;
  const xmlNode* node_;
  // An element has few attributes: they live here, not on the heap.
  static constexpr std::size_t kInline = 8;
  std::array<Value, kInline> inline_{};
  std::size_t count_ = 0;
  std::vector<Value> more_;
  std::forward_list<std::string> owned_;  // values libxml2 holds in several nodes
};

}  // namespace csl::frontend::xml_detail
