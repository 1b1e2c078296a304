// The RPL folder protocol (docs/ENGINE.md, "The RPL folder").
#include "runtime/engine/rpl_folder.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using testing::TempDir;
using testing::write_file;

TEST(RplFolder, NextExpectedFileIsReadWhole) {
  TempDir dir;
  RplFolder folder(dir.path().string());
  write_file(dir / "1.xml", "<RPL/>");
  RplPoll poll = folder.poll(1);
  EXPECT_EQ(poll.status, RplPoll::Status::Ready);
  EXPECT_EQ(poll.name, "1.xml");
  EXPECT_EQ(poll.text, "<RPL/>");
  EXPECT_EQ(folder.poll(2).status, RplPoll::Status::Absent);
}

TEST(RplFolder, TmpFilesAreIgnored) {
  TempDir dir;
  RplFolder folder(dir.path().string());
  write_file(dir / "1.xml.tmp", "<RPL>half writ");
  EXPECT_EQ(folder.poll(1).status, RplPoll::Status::Absent);
  EXPECT_FALSE(folder.next_present_after(0).has_value());
  std::filesystem::rename(dir / "1.xml.tmp", dir / "1.xml");
  EXPECT_EQ(folder.poll(1).status, RplPoll::Status::Ready);
}

TEST(RplFolder, SkippedNumberIsReportedNotSkipped) {
  TempDir dir;
  RplFolder folder(dir.path().string());
  write_file(dir / "4.xml", "<RPL/>");
  write_file(dir / "7.xml", "<RPL/>");
  write_file(dir / "03.xml", "<RPL/>");  // not a number the folder uses
  write_file(dir / "5.csl", "");
  EXPECT_EQ(folder.poll(3).status, RplPoll::Status::Absent);
  EXPECT_EQ(folder.next_present_after(3), 4);
  EXPECT_EQ(folder.next_present_after(4), 7);
  EXPECT_FALSE(folder.next_present_after(7).has_value());
}

TEST(RplFolder, UnreadableFileIsRejectedWithAReason) {
  TempDir dir;
  RplFolder folder(dir.path().string());
  std::filesystem::create_directory(dir / "1.xml");
  RplPoll poll = folder.poll(1);
  EXPECT_EQ(poll.status, RplPoll::Status::Unreadable);
  EXPECT_EQ(poll.error, "is a directory, not a file");

  std::filesystem::create_symlink(dir / "nowhere.xml", dir / "2.xml");
  poll = folder.poll(2);
  EXPECT_EQ(poll.status, RplPoll::Status::Unreadable);
  EXPECT_EQ(poll.error, "is a symbolic link (a patch must be a regular file in the folder)");
}

TEST(RplFolder, RejectionFileSitsBesideTheFile) {
  RplFolder folder("/some/dir");
  EXPECT_EQ(folder.rejection_path(12), "/some/dir/12.xml.rejected.txt");
}

}  // namespace
}  // namespace csl::runtime
