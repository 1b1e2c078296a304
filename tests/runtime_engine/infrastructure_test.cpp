// The small pieces: clock rules, atomic writes, locks, the content hash, the report codec.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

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
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(50));
}

TEST(Clock, WallClockSleepsToThePeriodBoundary) {
  WallClock clock(0.05, 10);
  auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(clock.wait_for_cycle(10, nullptr));  // the first cycle runs at once
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(20));
  ASSERT_TRUE(clock.wait_for_cycle(13, nullptr));
  auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_GE(elapsed, std::chrono::milliseconds(149));
  EXPECT_LT(elapsed, std::chrono::milliseconds(400));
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

TEST(AtomicFile, FullDiskLeavesTheOldFile) {
  // /dev/full answers every write with ENOSPC; a symlink named like the temporary makes
  // write_file_atomic write into it (O_TRUNC on a device is harmless).
  TempDir dir;
  ASSERT_TRUE(write_file_atomic(dir / "a.xml", "old").ok);
  std::filesystem::create_symlink("/dev/full", dir / "a.xml.tmp");
  WriteResult r = write_file_atomic(dir / "a.xml", "new");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("No space left on device"), std::string::npos) << r.error;
  EXPECT_EQ(testing::read_file(dir / "a.xml"), "old");
}

TEST(FileLock, SecondHolderIsRefused) {
  TempDir dir;
  std::string error;
  auto first = FileLock::acquire(dir / "lock", error);
  ASSERT_TRUE(first.has_value()) << error;
  auto second = FileLock::acquire(dir / "lock", error);
  EXPECT_FALSE(second.has_value());
  EXPECT_NE(error.find("locked by another engine"), std::string::npos) << error;
  first.reset();
  EXPECT_TRUE(FileLock::acquire(dir / "lock", error).has_value());
}

TEST(ContentHash, IsStableFnv1a) {
  EXPECT_EQ(content_hash(""), "cbf29ce484222325");
  EXPECT_NE(content_hash("<RPL/>"), content_hash("<RPL />"));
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
