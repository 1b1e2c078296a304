#pragma once
// Internal: writes canonical XML text: the XML declaration, one element a line,
// 2-space indentation, attributes in the order given, values escaped, empty elements
// as <NAME .../>, a final newline.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace csl::frontend::xml_detail {

using XmlAttributes = std::vector<std::pair<std::string_view, std::string>>;

class XmlEmitter {
 public:
  XmlEmitter();
  void empty(std::string_view name, const XmlAttributes& attributes = {});
  void open(std::string_view name, const XmlAttributes& attributes = {});
  void close(std::string_view name);
  [[nodiscard]] std::string finish() &&;

 private:
  void start_tag(std::string_view name, const XmlAttributes& attributes);
  std::string out_;
  int depth_ = 0;
};

// An attribute value escaped for double quotes. Characters XML 1.0 cannot hold (other
// control characters, invalid UTF-8) become U+FFFD, so the output is always
// well-formed; tab, newline and carriage return are written as character references so
// that they survive attribute-value normalisation.
std::string escape_attribute(std::string_view value);

}  // namespace csl::frontend::xml_detail
