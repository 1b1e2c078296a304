#include "support/source.h"

#include <algorithm>
#include <cstring>
#include <tuple>

namespace csl {

bool location_less(const Location& a, const Location& b) {
  return std::tuple(a.file.index, a.line, a.column) < std::tuple(b.file.index, b.line, b.column);
}

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  const char* begin = text_.data();
  const char* end = begin + text_.size();
  for (const char* p = begin; (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)))) != nullptr;) {
    ++p;
    line_starts_.push_back(static_cast<std::size_t>(p - begin));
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

Location SourceFile::locate_after(SourceId self, std::size_t offset, Location near) const {
  std::size_t line_index = near.line;  // 1-based
  if (line_index == 0 || line_index > line_starts_.size() || line_starts_[line_index - 1] > offset) {
    return locate(self, offset);
  }
  // A few lines on at most, else the binary search.
  for (int steps = 0; line_index < line_starts_.size() && line_starts_[line_index] <= offset; ++line_index) {
    if (++steps > 8) return locate(self, offset);
  }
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
