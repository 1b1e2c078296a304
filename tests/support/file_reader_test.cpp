// The one reader of user files (support/file_reader.h).
#include "support/file_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace csl {
namespace {

namespace fs = std::filesystem;

// A per-process temporary file, removed at the end of the test.
class TempFile {
 public:
  explicit TempFile(const std::string& text)
      : path_(fs::temp_directory_path() / ("csl-file-reader-" + std::to_string(::getpid()) + ".txt")) {
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TempFile() { fs::remove(path_); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  [[nodiscard]] std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

TEST(FileReader, ReadsARegularFileWholeWithoutDoublingItsBufferToFindTheEnd) {
  const std::string text(3'000'000, 'x');
  TempFile file(text);
  FileContents contents = read_file(file.path());
  ASSERT_FALSE(contents.error) << *contents.error;
  EXPECT_EQ(contents.text, text);
  // One byte of room for the read that finds the end: no second buffer of twice the size.
  EXPECT_LT(contents.text.capacity(), text.size() + 4096);
}

TEST(FileReader, AFileOfExactlyTheLimitIsReadAndOneByteMoreIsRefused) {
  TempFile file(std::string(1000, 'y'));
  FileContents fits = read_file(file.path(), FileReadOptions{1000, true});
  ASSERT_FALSE(fits.error) << *fits.error;
  EXPECT_EQ(fits.text.size(), 1000u);
  FileContents over = read_file(file.path(), FileReadOptions{999, true});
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
