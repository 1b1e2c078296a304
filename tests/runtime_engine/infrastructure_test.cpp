// The small pieces: clock rules, atomic writes, locks, the content hash, the report codec.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <limits>

#include "runtime/engine/atomic_file.h"
#include "runtime/engine/clock.h"
#include "runtime/engine/content_hash.h"
#include "runtime/engine/file_lock.h"
#include "runtime/engine/report_codec.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using testing::TempDir;

TEST(Clock, CycleKRunsAtKTimesPeriodFirstAtZero) {
  EXPECT_EQ(cycle_time(0, 0.25), 0.0);
  EXPECT_EQ(cycle_time(40, 0.25), 10.0);
}

TEST(Clock, UntilIncludesEveryCycleWithTimeAtMostS) {
  EXPECT_EQ(last_cycle_until(10, 0.25), 40);
  EXPECT_EQ(last_cycle_until(10.1, 0.25), 40);
  EXPECT_EQ(last_cycle_until(0, 0.25), 0);
  EXPECT_EQ(last_cycle_until(0.3, 0.1), 3);  // 3 x 0.1 = 0.30000000000000004
  EXPECT_EQ(last_cycle_until(0.29, 0.1), 2);
}

TEST(Clock, SimulatedClockNeverWaits) {
  SimulatedClock clock;
  auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(clock.wait_for_cycle(k, nullptr));
  // Waiting even 1 ms a cycle would take a second; a loaded machine takes far less.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(500));
}

TEST(Clock, WallClockSleepsToThePeriodBoundary) {
  // A period long enough that the upper bounds hold on a loaded CI machine.
  WallClock clock(0.3, 10);
  auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(clock.wait_for_cycle(10, nullptr));  // the first cycle runs at once
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(250));
  ASSERT_TRUE(clock.wait_for_cycle(13, nullptr));
  auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_GE(elapsed, std::chrono::milliseconds(899));
  EXPECT_LT(elapsed, std::chrono::milliseconds(2500));
}

TEST(Clock, WallClockWaitEndsOnStop) {
  WallClock clock(10.0, 0);
  std::atomic<bool> stop{true};
  EXPECT_FALSE(clock.wait_for_cycle(5, &stop));
}

TEST(AtomicFile, WritesWholeAndLeavesNoTemporary) {
  TempDir dir;
  ASSERT_TRUE(write_file_atomic(dir / "a.xml", "one").ok);
  ASSERT_TRUE(write_file_atomic(dir / "a.xml", "two").ok);
  EXPECT_EQ(testing::read_file(dir / "a.xml"), "two");
  EXPECT_FALSE(testing::exists(dir / "a.xml.tmp"));
}

TEST(AtomicFile, FolderUnderARegularFileIsAClearError) {
  // Fails for root too (ENOTDIR), unlike permission bits.
  TempDir dir;
  testing::write_file(dir / "file", "x");
  WriteResult r = write_file_atomic(dir / "file/a.xml", "text");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("a.xml: cannot create temporary file: Not a directory"),
            std::string::npos)
      << r.error;
}

TEST(AtomicFile, FailedWriteLeavesTheOldFile) {
  // A file size limit makes write() fail (EFBIG) for root too, unlike permission bits.
  TempDir dir;
  ASSERT_TRUE(write_file_atomic(dir / "a.xml", "old").ok);
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit tiny = saved;
  tiny.rlim_cur = 4;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &tiny), 0);
  WriteResult r = write_file_atomic(dir / "a.xml", "new and longer than four bytes");
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("a.xml: cannot write: File too large"), std::string::npos) << r.error;
  EXPECT_EQ(testing::read_file(dir / "a.xml"), "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                          std::filesystem::directory_iterator()),
            1)
      << "the temporary is removed";
}

TEST(AtomicFile, NeverWritesThroughASymlinkPlantedAtTheTemporaryOrTheTarget) {
  TempDir dir;
  testing::write_file(dir / "victim", "secret");
  std::filesystem::create_symlink(dir / "victim", dir / "a.xml.tmp");  // the old fixed name
  std::filesystem::create_symlink(dir / "victim", dir / "b.xml");
  ASSERT_TRUE(write_file_atomic(dir / "a.xml", "one").ok);
  ASSERT_TRUE(write_file_atomic(dir / "b.xml", "two").ok);
  EXPECT_EQ(testing::read_file(dir / "victim"), "secret");
  EXPECT_EQ(testing::read_file(dir / "a.xml"), "one");
  EXPECT_FALSE(std::filesystem::is_symlink(dir / "b.xml")) << "the link itself is replaced";
  EXPECT_EQ(testing::read_file(dir / "b.xml"), "two");
}

TEST(AtomicFile, TemporaryNamesAreUnpredictable) {
  TempDir dir;
  std::string error;
  const std::string a = write_temporary(dir.path().string(), "x", "1", SyncMode::None,
                                        kPrivateFileMode, error);
  const std::string b = write_temporary(dir.path().string(), "x", "2", SyncMode::None,
                                        kPrivateFileMode, error);
  ASSERT_FALSE(a.empty()) << error;
  ASSERT_FALSE(b.empty()) << error;
  EXPECT_NE(a, b);
  struct stat st {};
  ASSERT_EQ(::stat(a.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(FolderLock, SecondHolderIsRefused) {
  TempDir dir;
  std::string error;
  auto first = FolderLock::acquire(dir.path().string(), error);
  ASSERT_TRUE(first.has_value()) << error;
  auto second = FolderLock::acquire(dir.path().string(), error);
  EXPECT_FALSE(second.has_value());
  EXPECT_NE(error.find("locked by another engine"), std::string::npos) << error;
  first.reset();
  EXPECT_TRUE(FolderLock::acquire(dir.path().string(), error).has_value());
}

TEST(FolderLock, LocksTheFolderNotAFileInIt) {
  // Nothing to delete to steal the lock, and nothing written: a planted link is left alone.
  TempDir dir;
  testing::write_file(dir / "victim", "secret");
  std::filesystem::create_symlink(dir / "victim", dir / ".cslrun.lock");
  std::filesystem::create_symlink(dir / "victim", dir / "cslrun.lock");
  std::string error;
  auto first = FolderLock::acquire(dir.path().string(), error);
  ASSERT_TRUE(first.has_value()) << error;
  std::filesystem::remove(dir / ".cslrun.lock");
  std::filesystem::remove(dir / "cslrun.lock");
  EXPECT_FALSE(FolderLock::acquire(dir.path().string(), error).has_value());
  EXPECT_EQ(testing::read_file(dir / "victim"), "secret");
}

TEST(ContentHash, IsStableFnv1a) {
  EXPECT_EQ(content_hash(""), "cbf29ce484222325");
  EXPECT_NE(content_hash("<RPL/>"), content_hash("<RPL />"));
}

TEST(ReportCodec, RecordsWithANonFiniteNumberAreDroppedSoTheReportCanBeJournaled) {
  CcsReport report;
  ir::TaskRecord good;
  good.id = "1";
  good.cost = 10;
  ir::TaskRecord bad = good;
  bad.id = "2";
  bad.cost = std::numeric_limits<double>::quiet_NaN();
  report.task_updates = {good, bad};
  ir::ResourceState resources;
  resources.agent_id = "uav1";
  ir::ResourceRecord here;
  here.agent_id = "uav1";
  here.lat = 35;
  ir::ResourceRecord lost = here;
  lost.agent_id = "uav2";
  lost.lat = std::numeric_limits<double>::infinity();
  resources.resources = {here, lost};
  report.resources = resources;
  ASSERT_TRUE(non_finite_field(report).has_value());

  const std::vector<std::string> dropped = drop_non_finite_records(report);
  EXPECT_EQ(dropped.size(), 2u);
  EXPECT_FALSE(non_finite_field(report).has_value());
  ASSERT_EQ(report.task_updates.size(), 1u);
  EXPECT_EQ(report.task_updates[0].id, "1");
  ASSERT_EQ(report.resources->resources.size(), 1u);
  EXPECT_EQ(report.resources->resources[0].agent_id, "uav1");
}

TEST(ReportCodec, RoundTripsEveryField) {
  CcsReport report;
  ir::TaskRecord t;
  t.id = "352";
  t.mission = "7";
  t.creation_time = 0.25;
  t.status = ir::TaskStatus::Assigned;
  t.status_time = 1.0 / 3.0;
  t.agent_id = "uav1";
  t.step = 2;
  t.cost = 1234.5;
  report.task_updates.push_back(t);
  ir::ResourceState rs;
  rs.agent_id = "fleet";
  rs.send_time = 2;
  ir::ResourceRecord r;
  r.agent_id = "uav1";
  r.task_id = "352";
  r.status = ir::ResourceStatus::Assigned;
  r.lat = 35.123456789;
  r.lon = -120.5;
  r.yaw = 90;
  r.error_message = "low \"fuel\"";
  rs.resources.push_back(r);
  report.resources = rs;

  std::string error;
  auto back = decode_report(encode_report(report), error);
  ASSERT_TRUE(back.has_value()) << error;
  ASSERT_EQ(back->task_updates.size(), 1u);
  EXPECT_EQ(back->task_updates[0].status_time, 1.0 / 3.0);
  EXPECT_EQ(back->task_updates[0].agent_id, "uav1");
  EXPECT_EQ(back->task_updates[0].step, 2);
  ASSERT_TRUE(back->resources.has_value());
  EXPECT_EQ(back->resources->resources[0].lat, 35.123456789);
  EXPECT_EQ(back->resources->resources[0].yaw, 90);
  EXPECT_FALSE(back->resources->resources[0].pitch.has_value());
  EXPECT_EQ(back->resources->resources[0].error_message, "low \"fuel\"");
  EXPECT_FALSE(decode_report("{nope", error).has_value());
}

}  // namespace
}  // namespace csl::runtime
