#pragma once
// Internal: line and column of every element and attribute. libxml2 keeps only a line
// per element (that of the end of its start tag), so after a successful parse we scan
// the text for start tags, which come in document order, and pair them with the
// elements of the tree. If the scan and the tree ever disagree (e.g. a UTF-16 file)
// the remaining elements fall back to libxml2's line with column 0.
//
// The pairing is kept in the tree itself: each paired element's _private field (which
// libxml2 leaves to the application) holds its tag number + 1, so a lookup is O(1) and
// costs no memory per element beyond the tag table.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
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

  // One start tag of the text (offsets fit 32 bits: the readers take at most 16 MiB);
  // its attributes are attributes_[first, first + count).
  struct Tag {
    std::uint32_t offset = 0;  // of the '<'
    std::uint32_t name_length = 0;
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    [[nodiscard]] std::string_view name(std::string_view text) const { return text.substr(offset + 1, name_length); }
  };
  struct Attribute {
    std::uint32_t offset = 0;  // of the name
    std::uint32_t length = 0;
    [[nodiscard]] std::string_view name(std::string_view text) const { return text.substr(offset, length); }
  };

 private:
  [[nodiscard]] Location at(std::size_t offset) const;
  [[nodiscard]] const Tag* tag_of(const xmlNode* node) const;

  const SourceFile* source_ = nullptr;
  SourceId file_;
  const xmlDoc* doc_ = nullptr;
  std::vector<Tag> tags_;
  std::vector<Attribute> attributes_;
};

// The start tags of a well-formed text, in document order, each with its attributes
// (none for a text of 4 GiB or more). root_children, if given, receives the number of
// elements directly inside the root (a capacity hint).
void scan_start_tags(std::string_view text, std::vector<SourcePositions::Tag>& tags,
                     std::vector<SourcePositions::Attribute>& attributes,
                     std::size_t* root_children = nullptr);

// "prefix:name" or "name".
std::string qualified_name(const xmlNode* node);

}  // namespace csl::frontend::xml_detail
