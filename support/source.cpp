#include "support/source.h"

#include <algorithm>
#include <tuple>

namespace csl {

bool location_less(const Location& a, const Location& b) {
  return std::tuple(a.file.index, a.line, a.column) < std::tuple(b.file.index, b.line, b.column);
}

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
}

std::string_view SourceFile::line(std::uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  std::size_t begin = line_starts_[line - 1];
  std::size_t end = line < line_starts_.size() ? line_starts_[line] : text_.size();
  std::string_view view(text_.data() + begin, end - begin);
  while (!view.empty() && (view.back() == '\n' || view.back() == '\r')) view.remove_suffix(1);
  return view;
}

Location SourceFile::locate(SourceId self, std::size_t offset) const {
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  auto line_index = static_cast<std::size_t>(it - line_starts_.begin());  // 1-based line
  std::size_t column = offset - line_starts_[line_index - 1] + 1;
  return Location{self, static_cast<std::uint32_t>(line_index), static_cast<std::uint32_t>(column)};
}

SourceId SourceManager::add(std::string path, std::string text) {
  files_.emplace_back(std::move(path), std::move(text));
  return SourceId{static_cast<std::int32_t>(files_.size() - 1)};
}

const SourceFile& SourceManager::file(SourceId id) const {
  return files_.at(static_cast<std::size_t>(id.index));
}

}  // namespace csl
