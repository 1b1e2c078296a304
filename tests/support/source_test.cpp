// Locations of byte offsets (support/source.h).
#include "support/source.h"

#include <gtest/gtest.h>

#include <string>

namespace csl {
namespace {

TEST(SourceFile, LocatingAfterAnyEarlierLocationGivesWhatLocateGives) {
  std::string text;
  for (int line = 0; line < 40; ++line) text += std::string(static_cast<std::size_t>(line % 7), 'x') + "\n";
  text += "\n\nlast line without a newline";
  const SourceFile file("f", text);
  const SourceId id{0};
  for (std::size_t near = 0; near <= text.size(); near += 3) {
    const Location from = file.locate(id, near);
    for (std::size_t offset = 0; offset <= text.size(); ++offset) {
      ASSERT_EQ(file.locate_after(id, offset, from), file.locate(id, offset)) << near << " " << offset;
    }
  }
  // An unknown or foreign hint is only a hint.
  EXPECT_EQ(file.locate_after(id, 10, Location{}), file.locate(id, 10));
  EXPECT_EQ(file.locate_after(id, 10, Location{id, 9999, 1}), file.locate(id, 10));
}

TEST(SourceFile, CountsLinesAtEveryNewline) {
  const SourceFile file("f", "a\n\nbc\n");
  EXPECT_EQ(file.line_count(), 4u);
  EXPECT_EQ(file.line(3), "bc");
  EXPECT_EQ(file.locate(SourceId{0}, 4), (Location{SourceId{0}, 3, 2}));
}

}  // namespace
}  // namespace csl
