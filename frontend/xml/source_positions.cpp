#include "frontend/xml/source_positions.h"

#include <algorithm>

namespace csl::frontend::xml_detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Scans a well-formed document's start tags. The scan only has to skip what can hold a
// '<' that is not a tag: comments, CDATA sections, processing instructions and the
// DOCTYPE (whose internal subset may hold quoted strings and comments). Text and
// attribute values cannot hold a raw '<' in well-formed XML.
class TagScanner {
 public:
  explicit TagScanner(std::string_view text) : text_(text) {}

  // Appends every start tag to tags, and its attributes to attributes.
  // Returns the number of tags directly inside the root.
  std::size_t scan(std::vector<SourcePositions::Tag>& tags,
                   std::vector<SourcePositions::Attribute>& attributes) {
    std::size_t i = 0;
    std::size_t depth = 0;
    std::size_t root_children = 0;
    while ((i = text_.find('<', i)) != std::string_view::npos) {
      std::string_view rest = text_.substr(i);
      if (rest.starts_with("<!--")) {
        i = skip_past(i + 4, "-->");
      } else if (rest.starts_with("<![CDATA[")) {
        i = skip_past(i + 9, "]]>");
      } else if (rest.starts_with("<?")) {
        i = skip_past(i + 2, "?>");
      } else if (rest.starts_with("<!")) {
        i = skip_doctype(i + 2);
      } else if (rest.starts_with("</")) {
        i = skip_past(i + 2, ">");
        if (depth > 0) --depth;
      } else {
        tags.push_back(start_tag(i, attributes));
        i = end_;
        if (depth == 1) ++root_children;
        if (!self_closing_) ++depth;
      }
    }
    return root_children;
  }

 private:
  std::size_t skip_past(std::size_t from, std::string_view end) const {
    std::size_t at = text_.find(end, from);
    return at == std::string_view::npos ? text_.size() : at + end.size();
  }

  std::size_t skip_quoted(std::size_t at) const {  // at: the opening quote
    std::size_t close = text_.find(text_[at], at + 1);
    return close == std::string_view::npos ? text_.size() : close + 1;
  }

  std::size_t skip_doctype(std::size_t i) const {
    int brackets = 0;
    while (i < text_.size()) {
      char c = text_[i];
      if (c == '"' || c == '\'') {
        i = skip_quoted(i);
      } else if (text_.substr(i).starts_with("<!--")) {
        i = skip_past(i + 4, "-->");
      } else if (text_.substr(i).starts_with("<?")) {
        i = skip_past(i + 2, "?>");
      } else {
        if (c == '[') ++brackets;
        if (c == ']') --brackets;
        ++i;
        if (c == '>' && brackets <= 0) break;
      }
    }
    return i;
  }

  std::size_t name_end(std::size_t i) const {
    while (i < text_.size() && !is_space(text_[i]) && text_[i] != '/' && text_[i] != '>' &&
           text_[i] != '=') {
      ++i;
    }
    return i;
  }

  SourcePositions::Tag start_tag(std::size_t at,
                                 std::vector<SourcePositions::Attribute>& attributes) {
    SourcePositions::Tag tag;
    tag.offset = static_cast<std::uint32_t>(at);
    tag.first = static_cast<std::uint32_t>(attributes.size());
    std::size_t i = name_end(at + 1);
    tag.name_length = static_cast<std::uint32_t>(i - at - 1);
    while (i < text_.size()) {
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size() || text_[i] == '>' || text_[i] == '/') break;
      std::size_t name_start = i;
      i = name_end(i);
      if (i == name_start) {  // not well formed after all: stop here
        ++i;
        break;
      }
      attributes.push_back({static_cast<std::uint32_t>(name_start), static_cast<std::uint32_t>(i - name_start)});
      while (i < text_.size() && (is_space(text_[i]) || text_[i] == '=')) ++i;
      if (i < text_.size() && (text_[i] == '"' || text_[i] == '\'')) i = skip_quoted(i);
    }
    self_closing_ = i < text_.size() && text_[i] == '/';
    end_ = std::min(text_.size(), i + 1);
    tag.count = static_cast<std::uint32_t>(attributes.size()) - tag.first;
    return tag;
  }

  std::string_view text_;
  std::size_t end_ = 0;
  bool self_closing_ = false;
};

}  // namespace

std::string qualified_name(const xmlNode* node) {
  std::string name;
  if (node->ns != nullptr && node->ns->prefix != nullptr) {
    name = reinterpret_cast<const char*>(node->ns->prefix);
    name += ':';
  }
  if (node->name != nullptr) name += reinterpret_cast<const char*>(node->name);
  return name;
}

namespace {

// qualified_name(node) == name, without building the string.
bool has_name(const xmlNode* node, std::string_view name) {
  if (node->ns != nullptr && node->ns->prefix != nullptr) {
    std::string_view prefix = reinterpret_cast<const char*>(node->ns->prefix);
    if (!name.starts_with(prefix) || name.size() <= prefix.size() || name[prefix.size()] != ':') {
      return false;
    }
    name.remove_prefix(prefix.size() + 1);
  }
  std::string_view local = node->name != nullptr ? reinterpret_cast<const char*>(node->name) : "";
  return name == local;
}

}  // namespace

void scan_start_tags(std::string_view text, std::vector<SourcePositions::Tag>& tags,
                     std::vector<SourcePositions::Attribute>& attributes,
                     std::size_t* root_children) {
  if (text.size() >= (std::size_t{1} << 32)) return;
  // Every start tag begins with '<': their number bounds the tags (and, roughly, the
  // attributes), so the tables are allocated once.
  auto opens = static_cast<std::size_t>(std::count(text.begin(), text.end(), '<'));
  tags.reserve(opens);
  attributes.reserve(opens * 2);
  std::size_t children = TagScanner(text).scan(tags, attributes);
  if (root_children != nullptr) *root_children = children;
}

SourcePositions::SourcePositions(const SourceManager& sources, SourceId file, xmlDoc* doc)
    : source_(&sources.file(file)), file_(file), doc_(doc) {
  scan_start_tags(source_->text(), tags_, attributes_);
  // Pair the elements, in document order, with the tags; iterative, so that no input
  // can make this recurse.
  std::size_t next = 0;
  xmlNode* node = xmlDocGetRootElement(doc);
  while (node != nullptr) {
    if (node->type == XML_ELEMENT_NODE) {
      if (next >= tags_.size() || !has_name(node, tags_[next].name(source_->text()))) break;
      node->_private = reinterpret_cast<void*>(static_cast<std::uintptr_t>(++next));
    }
    if (node->type == XML_ELEMENT_NODE && node->children != nullptr) {
      node = node->children;
      continue;
    }
    while (node != nullptr && node->next == nullptr) {
      node = node->parent;
      if (node != nullptr && node->type != XML_ELEMENT_NODE) node = nullptr;
    }
    if (node != nullptr) node = node->next;
  }
}

Location SourcePositions::at(std::size_t offset) const { return source_->locate(file_, offset); }

const SourcePositions::Tag* SourcePositions::tag_of(const xmlNode* node) const {
  if (node == nullptr || node->type != XML_ELEMENT_NODE || node->doc != doc_) return nullptr;
  auto number = reinterpret_cast<std::uintptr_t>(node->_private);
  if (number == 0 || number > tags_.size()) return nullptr;
  return &tags_[number - 1];
}

Location SourcePositions::element(const xmlNode* node) const {
  if (const Tag* tag = tag_of(node)) return at(tag->offset);
  long line = xmlGetLineNo(node);
  return Location{file_, line > 0 ? static_cast<std::uint32_t>(line) : 0, 0};
}

Location SourcePositions::attribute(const xmlNode* node, std::string_view name) const {
  if (const Tag* tag = tag_of(node)) {
    for (std::uint32_t i = tag->first; i < tag->first + tag->count; ++i) {
      if (attributes_[i].name(source_->text()) == name) return at(attributes_[i].offset);
    }
  }
  return element(node);
}

}  // namespace csl::frontend::xml_detail
