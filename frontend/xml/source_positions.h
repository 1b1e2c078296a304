#pragma once
// Internal: line and column of every element and attribute. libxml2 keeps only a line
// per element (that of the end of its start tag), so after a successful parse we scan
// the text for start tags, which come in document order, and pair them with the
// elements of the tree. If the scan and the tree ever disagree (e.g. a UTF-16 file)
// the remaining elements fall back to libxml2's line with column 0.
#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "frontend/xml/libxml_ptr.h"
#include "support/source.h"

namespace csl::frontend::xml_detail {

class SourcePositions {
 public:
  SourcePositions() = default;
  SourcePositions(const SourceManager& sources, SourceId file, xmlDoc* doc);

  // The position of the '<' of the element's start tag.
  [[nodiscard]] Location element(const xmlNode* node) const;
  // The position of the attribute's name; the element's position if not found.
  [[nodiscard]] Location attribute(const xmlNode* node, std::string_view name) const;
  [[nodiscard]] SourceId file() const { return file_; }

 private:
  struct Tag {
    std::size_t offset = 0;
    std::string_view name;
    std::vector<std::pair<std::string_view, std::size_t>> attributes;
  };
  [[nodiscard]] Location at(std::size_t offset) const;

  const SourceFile* source_ = nullptr;
  SourceId file_;
  std::vector<Tag> tags_;
  std::unordered_map<const xmlNode*, std::size_t> tag_of_;
};

// "prefix:name" or "name".
std::string qualified_name(const xmlNode* node);

}  // namespace csl::frontend::xml_detail
