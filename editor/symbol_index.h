#pragma once
// Where every id of a document is declared and used, from the AST's locations: what go
// to definition, find references, rename, hover and document symbols look up. Ids have
// two spaces (docs/SEMANTICS.md section 1): missions, transitions and arcs share one,
// tasks (and so tokens) have their own; a composite mission is a scope for structure,
// not for names, so an id means the same element at every depth. An RPL patch is
// indexed together with its controller (add the controller first): its ids resolve
// against the controller's declarations and its own `add`s.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/ast.h"
#include "support/source.h"

namespace csl::editor {

enum class IdSpace { Element, Task };

// One place an id is written: its extent in the source (the id as written, quotes
// included; for XML the attribute value).
struct Occurrence {
  IdSpace space = IdSpace::Element;
  std::string id;
  Location location;        // first byte of the id
  std::uint32_t length = 0; // bytes
  bool declaration = false;
};

struct Declaration {
  IdSpace space = IdSpace::Element;
  std::string id;
  ir::ElementKind kind = ir::ElementKind::Mission;
  const ast::Element* element = nullptr;  // in the indexed AST (which must outlive the index)
  std::size_t occurrence = 0;             // its Occurrence
  std::optional<std::string> parent;      // the composite mission it is inside
};

class SymbolIndex {
 public:
  // Indexes a document read from `sources` (the AST must outlive the index).
  void add(const ast::Document& document, const SourceManager& sources);

  [[nodiscard]] const Occurrence* occurrence_at(SourceId file, std::uint32_t line, std::uint32_t column) const;
  [[nodiscard]] const Declaration* declaration(IdSpace space, const std::string& id) const;
  [[nodiscard]] std::vector<const Occurrence*> occurrences(IdSpace space, const std::string& id) const;
  [[nodiscard]] const std::vector<Declaration>& declarations() const { return declarations_; }
  [[nodiscard]] const Occurrence& occurrence(std::size_t i) const { return occurrences_[i]; }
  // The input and output arcs at a transition (declaration order).
  [[nodiscard]] std::vector<const Declaration*> arcs_of(const std::string& transition) const;
  // What hover says about an id (Markdown), or nothing when it is not declared.
  [[nodiscard]] std::optional<std::string> describe(IdSpace space, const std::string& id) const;

 private:
  void element(const ast::Element& e, const std::optional<std::string>& parent);
  void reference(IdSpace space, const ast::Ref& ref);
  std::size_t record(IdSpace space, const ast::Ref& ref, bool declaration);
  void sort_positions();

  const SourceManager* sources_ = nullptr;
  std::vector<Occurrence> occurrences_;
  std::vector<Declaration> declarations_;
  std::map<std::pair<IdSpace, std::string>, std::size_t> by_id_;  // first declaration
  std::vector<std::size_t> untyped_deletes_;  // `delete X;`: a task only if no element is X
  // Occurrence indexes sorted by (file, line, column): a position is a binary search.
  std::vector<std::size_t> by_position_;
};

// The extent of the id written at `column` (1-based, bytes) of `line`: a quoted string,
// an XML attribute's value (`name="value"`), or a bare word. {column, 0} if none.
std::pair<std::uint32_t, std::uint32_t> id_extent(std::string_view line, std::uint32_t column);

}  // namespace csl::editor
