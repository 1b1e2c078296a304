#include <gtest/gtest.h>

#include "editor/text_edits.h"

namespace csl::editor {
namespace {

std::string apply_edits(const std::string& before, const std::vector<LineEdit>& edits) {
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < before.size();) {
    std::size_t end = before.find('\n', start);
    end = end == std::string::npos ? before.size() : end + 1;
    lines.push_back(before.substr(start, end - start));
    start = end;
  }
  for (auto it = edits.rbegin(); it != edits.rend(); ++it) {
    lines.erase(lines.begin() + it->first_line, lines.begin() + it->end_line);
    lines.insert(lines.begin() + it->first_line, it->text);
  }
  std::string out;
  for (const std::string& l : lines) out += l;
  return out;
}

TEST(LineEdits, TouchOnlyTheLinesThatChange) {
  const std::string before = "a\nb\nc\nd\ne\n";
  const std::string after = "a\nB\nc\nd\nE\nf\n";
  const std::vector<LineEdit> edits = line_edits(before, after);
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_EQ(edits[0].first_line, 1u);
  EXPECT_EQ(edits[0].end_line, 2u);
  EXPECT_EQ(edits[0].text, "B\n");
  EXPECT_EQ(apply_edits(before, edits), after);
}

TEST(LineEdits, NoneForEqualTexts) { EXPECT_TRUE(line_edits("a\nb\n", "a\nb\n").empty()); }

TEST(LineEdits, OneEditForTheMiddleWhenItIsTooLargeToCompare) {
  const std::vector<LineEdit> edits = line_edits("a\nx\ny\nz\n", "a\np\nq\nz\n", 1);
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(apply_edits("a\nx\ny\nz\n", edits), "a\np\nq\nz\n");
}

}  // namespace
}  // namespace csl::editor
