#include "editor/text_edits.h"

#include <algorithm>

namespace csl::editor {
namespace {

// Lines with their terminators; a last line without '\n' is a line too.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    end = end == std::string_view::npos ? text.size() : end + 1;
    lines.push_back(text.substr(start, end - start));
    start = end;
  }
  return lines;
}

}  // namespace

std::vector<LineEdit> line_edits(std::string_view before, std::string_view after, std::size_t max_cells) {
  const std::vector<std::string_view> a = split_lines(before);
  const std::vector<std::string_view> b = split_lines(after);
  std::size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
  std::size_t suffix = 0;
  while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
         a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix]) {
    ++suffix;
  }
  const std::size_t n = a.size() - prefix - suffix;
  const std::size_t m = b.size() - prefix - suffix;
  std::vector<LineEdit> edits;
  auto joined = [&](std::size_t from, std::size_t to) {
    std::string text;
    for (std::size_t k = from; k < to; ++k) text += b[k];
    return text;
  };
  if (n == 0 && m == 0) return edits;
  if (n == 0 || m == 0 || n * m > max_cells) {
    edits.push_back({static_cast<std::uint32_t>(prefix), static_cast<std::uint32_t>(prefix + n),
                     joined(prefix, prefix + m)});
    return edits;
  }
  // lcs[i][j]: the longest common subsequence of a[prefix+i..] and b[prefix+j..].
  std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);
  auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return lcs[i * (m + 1) + j]; };
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t j = m; j-- > 0;) {
      at(i, j) = a[prefix + i] == b[prefix + j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
    }
  }
  std::size_t i = 0, j = 0;
  bool open = false;  // edits.back() is still growing
  while (i < n || j < m) {
    if (i < n && j < m && a[prefix + i] == b[prefix + j]) {
      open = false;
      ++i;
      ++j;
      continue;
    }
    if (!open) {
      edits.push_back({static_cast<std::uint32_t>(prefix + i), static_cast<std::uint32_t>(prefix + i), {}});
      open = true;
    }
    if (j < m && (i == n || at(i, j + 1) >= at(i + 1, j))) {
      edits.back().text += b[prefix + j++];
    } else {
      edits.back().end_line = static_cast<std::uint32_t>(prefix + ++i);
    }
  }
  return edits;
}

}  // namespace csl::editor
