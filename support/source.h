#pragma once
// Source files and locations: the one location model shared by every front end,
// the IR, the checker and the engine. A Location names a file by SourceId and a
// 1-based line and column (column 0 when a front end only knows the line, as
// libxml2 does for elements).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace csl {

struct SourceId {
  std::int32_t index = -1;
  [[nodiscard]] bool valid() const { return index >= 0; }
  friend bool operator==(SourceId, SourceId) = default;
};

struct Location {
  SourceId file;
  std::uint32_t line = 0;    // 1-based; 0 = unknown
  std::uint32_t column = 0;  // 1-based; 0 = unknown
  [[nodiscard]] bool known() const { return file.valid() && line > 0; }
  friend bool operator==(const Location&, const Location&) = default;
};

// Orders locations by file, then line, then column (unknown positions first).
bool location_less(const Location& a, const Location& b);

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string_view text() const { return text_; }
  // The text of a 1-based line without its line terminator; empty if out of range.
  [[nodiscard]] std::string_view line(std::uint32_t line) const;
  [[nodiscard]] std::uint32_t line_count() const {
    return static_cast<std::uint32_t>(line_starts_.size());
  }
  // Line/column (1-based) of a byte offset.
  [[nodiscard]] Location locate(SourceId self, std::size_t offset) const;
  // The same, searching forward from `near` (a location earlier in this file) first: a
  // reader that locates offsets in increasing order pays a step, not a binary search.
  [[nodiscard]] Location locate_after(SourceId self, std::size_t offset, Location near) const;

 private:
  std::string path_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
};

// Owns every source text read in one run; SourceIds index into it.
class SourceManager {
 public:
  SourceId add(std::string path, std::string text);
  [[nodiscard]] const SourceFile& file(SourceId id) const;
  [[nodiscard]] std::size_t size() const { return files_.size(); }

 private:
  std::vector<SourceFile> files_;
};

}  // namespace csl
