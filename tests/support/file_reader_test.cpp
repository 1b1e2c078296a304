// The one reader of user files (support/file_reader.h).
#include "support/file_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/common/temp_dir.h"

namespace csl {
namespace {

TEST(FileReader, ReadsARegularFileWholeWithoutDoublingItsBufferToFindTheEnd) {
  const std::string text(3'000'000, 'x');
  const test::TempDir dir("csl-file-reader");
  FileContents contents = read_file(dir.write("file.txt", text));
  ASSERT_FALSE(contents.error) << *contents.error;
  EXPECT_EQ(contents.text, text);
  // One byte of room for the read that finds the end: no second buffer of twice the size.
  EXPECT_LT(contents.text.capacity(), text.size() + 4096);
}

TEST(FileReader, AFileOfExactlyTheLimitIsReadAndOneByteMoreIsRefused) {
  const test::TempDir dir("csl-file-reader");
  const std::string file = dir.write("file.txt", std::string(1000, 'y'));
  FileContents fits = read_file(file, FileReadOptions{1000, true});
  ASSERT_FALSE(fits.error) << *fits.error;
  EXPECT_EQ(fits.text.size(), 1000u);
  FileContents over = read_file(file, FileReadOptions{999, true});
  ASSERT_TRUE(over.error);
  EXPECT_TRUE(over.text.empty());
}

TEST(FileReader, AReadErrorIsAMessageNamingThePath) {
  FileContents contents = read_file("/proc/self/mem");
  ASSERT_TRUE(contents.error);
  EXPECT_NE(contents.error->find("cannot read '/proc/self/mem'"), std::string::npos) << *contents.error;
}

}  // namespace
}  // namespace csl
