// The RPL folder protocol (docs/ENGINE.md, "The RPL folder").
#include "runtime/engine/rpl_folder.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/runtime_engine/engine_fixture.h"
#include "frontend/xml/limits.h"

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

TEST(RplFolder, RefusesAPatchFileThatIsASymlink) {
  TempDir dir;
  write_file(dir / "secret", "root:$6$hash:19000:0:99999:7:::\n");
  std::filesystem::create_symlink(dir / "secret", dir / "1.xml");
  std::filesystem::create_symlink("/proc/self/environ", dir / "2.xml");
  RplFolder folder(dir.path().string());
  for (int n : {1, 2}) {
    RplPoll poll = folder.poll(n);
    EXPECT_EQ(poll.status, RplPoll::Status::Unreadable) << n;
    EXPECT_TRUE(poll.text.empty()) << n;
    EXPECT_NE(poll.error.find("symbolic link"), std::string::npos) << poll.error;
  }
}

TEST(RplFolder, RefusesAFifoWithoutOpeningIt) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "1.xml").c_str(), 0600), 0);
  RplPoll poll = RplFolder(dir.path().string()).poll(1);
  EXPECT_EQ(poll.status, RplPoll::Status::Unreadable);
  EXPECT_EQ(poll.error, "not a regular file");
}

TEST(RplFolder, RefusesAPatchLargerThanTheLimitUnread) {
  TempDir dir;
  write_file(dir / "1.xml", std::string(101, 'x'));
  write_file(dir / "2.xml", std::string(100, 'x'));
  RplFolderLimits limits;
  limits.max_patch_bytes = 100;
  RplFolder folder(dir.path().string(), limits);
  RplPoll big = folder.poll(1);
  EXPECT_EQ(big.status, RplPoll::Status::Unreadable);
  EXPECT_TRUE(big.text.empty());
  EXPECT_NE(big.error.find("file too large (more than 100 bytes"), std::string::npos) << big.error;
  EXPECT_EQ(folder.poll(2).status, RplPoll::Status::Ready);
}

TEST(RplFolder, DefaultPatchLimitIsSixteenMebibytesWithinTheReadersLimit) {
  EXPECT_EQ(RplFolderLimits{}.max_patch_bytes, std::size_t{16} << 20);
  EXPECT_LE(RplFolderLimits{}.max_patch_bytes, frontend::XmlLimits{}.max_bytes);
}

TEST(RplFolder, RejectionFileIsCutAtItsLimitWithAMoreLine) {
  std::string text;
  for (int i = 0; i < 100; ++i) text += "line " + std::to_string(i) + "\n";
  const std::string cut = RplFolder::capped(text, 30);
  EXPECT_TRUE(cut.starts_with("line 0\nline 1\nline 2\nline 3\n")) << cut;
  EXPECT_NE(cut.find("... 96 more lines"), std::string::npos) << cut;
  EXPECT_EQ(RplFolder::capped("short\n", 30), "short\n");
}

TEST(RplFolder, RejectionFileIsPrivateAndNeverWrittenThroughASymlink) {
  TempDir dir;
  write_file(dir / "victim", "precious");
  std::filesystem::create_symlink(dir / "victim", dir / "1.xml.rejected.txt.tmp");
  std::filesystem::create_symlink(dir / "victim", dir / "2.xml.rejected.txt");
  RplFolder folder(dir.path().string());
  PosixFileWriter writer(SyncMode::None);
  ASSERT_TRUE(folder.write_rejection(writer, 1, "1.xml rejected\n").ok);
  ASSERT_TRUE(folder.write_rejection(writer, 2, "2.xml rejected\n").ok);
  EXPECT_EQ(testing::read_file(dir / "victim"), "precious");
  for (const char* name : {"1.xml.rejected.txt", "2.xml.rejected.txt"}) {
    struct stat st {};
    ASSERT_EQ(::lstat((dir / name).c_str(), &st), 0) << name;
    EXPECT_TRUE(S_ISREG(st.st_mode)) << name;
    EXPECT_EQ(st.st_mode & 077, 0u) << name << " is readable by others";
  }
}

TEST(RplFolder, SubmitTakesTheNextFreeNumberAndNeverReplacesAFile) {
  TempDir dir;
  RplFolder folder(dir.path().string());
  std::string error;
  EXPECT_EQ(folder.submit("<RPL/>", SyncMode::None, error), 1) << error;
  write_file(dir / "2.xml", "a user's");
  write_file(dir / "3.xml.rejected.txt", "");
  EXPECT_EQ(folder.submit("<RPL>b</RPL>", SyncMode::None, error), 4) << error;
  EXPECT_EQ(folder.submit("<RPL>c</RPL>", SyncMode::None, error, 10), 10) << error;
  EXPECT_EQ(testing::read_file(dir / "2.xml"), "a user's");
  EXPECT_EQ(testing::read_file(dir / "4.xml"), "<RPL>b</RPL>");
  // Only the numbered files: every temporary is gone.
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"1.xml", "10.xml", "2.xml", "3.xml.rejected.txt",
                                             "4.xml"}));
}

TEST(RplFolder, SubmitNamesEachNumberBeforeTheFileIsThere) {
  TempDir dir;
  RplFolder folder(dir.path().string());
  std::string error;
  std::vector<std::int64_t> named;
  std::vector<bool> present;
  // A writer that takes 1 between the scan and the link (as another process may):
  // submit() names 1, finds it taken, then names 2.
  const auto before_link = [&](std::int64_t n) {
    named.push_back(n);
    present.push_back(std::filesystem::exists(dir / (std::to_string(n) + ".xml")));
    if (n == 1) write_file(dir / "1.xml", "another writer's");
  };
  EXPECT_EQ(folder.submit("<RPL/>", SyncMode::None, error, 1, before_link), 2) << error;
  EXPECT_EQ(named, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(present, (std::vector<bool>{false, false}));
  EXPECT_EQ(testing::read_file(dir / "1.xml"), "another writer's");
  EXPECT_EQ(testing::read_file(dir / "2.xml"), "<RPL/>");
}

TEST(RplFolder, SubmitAsAcceptsItsOwnFileAgainAndRefusesAnother) {
  TempDir dir;
  RplFolder folder(dir.path().string());
  std::string error;
  ASSERT_TRUE(folder.submit_as(3, "<RPL/>", SyncMode::None, error)) << error;
  EXPECT_TRUE(folder.submit_as(3, "<RPL/>", SyncMode::None, error)) << error;
  EXPECT_FALSE(folder.submit_as(3, "<RPL>other</RPL>", SyncMode::None, error));
  EXPECT_NE(error.find("3.xml: another writer put a different file there"), std::string::npos)
      << error;
  EXPECT_EQ(testing::read_file(dir / "3.xml"), "<RPL/>");
}

}  // namespace
}  // namespace csl::runtime
