#pragma once
// The edits that turn one text into another, line by line: what the language server
// sends for formatting (the lines that change, not one whole-file replacement).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace csl::editor {

// Replaces lines [first_line, end_line) (0-based) of the old text with `text` (whole
// lines, each ending in '\n'; empty: the lines are deleted).
struct LineEdit {
  std::uint32_t first_line = 0;
  std::uint32_t end_line = 0;
  std::string text;
};

// Old lines kept are those of a longest common subsequence when the changed middle is
// small enough (at most max_cells line pairs compared), else the middle is one edit.
// Applied from last to first (or all at once, as LSP does), they give `after`.
std::vector<LineEdit> line_edits(std::string_view before, std::string_view after,
                                 std::size_t max_cells = std::size_t{4} << 20);

}  // namespace csl::editor
