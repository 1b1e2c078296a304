// The output documents written off the Publisher cycle (output_write_thread.h,
// EngineConfig::output_writes): the cycle does not wait for a write, the newest text of a
// file wins, a failed write ends the run at the next cycle, and the end of a run waits
// until every file holds its last text.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "runtime/engine/output_write_thread.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;
using namespace std::chrono_literals;

// Once closed, every write waits until the gate opens (or 20 s pass, so that a test that
// waits on the writer where it should not fails instead of hanging), then writes for real.
class GateWriter final : public FileWriter {
 public:
  using FileWriter::write_atomic;
  WriteResult write_atomic(const std::string& path, std::string_view content,
                           mode_t mode) override {
    std::unique_lock lock(mutex_);
    if (closed_) {
      ++waiting_;
      changed_.notify_all();
      changed_.wait_for(lock, 20s, [&] { return !closed_; });
      --waiting_;
    }
    writes.emplace_back(std::filesystem::path(path).filename().string(), std::string(content));
    lock.unlock();
    return real_.write_atomic(path, content, mode);
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  void open() {
    {
      std::lock_guard lock(mutex_);
      closed_ = false;
    }
    changed_.notify_all();
  }
  // Waits (10 s at most) until a write waits at the gate.
  bool wait_for_a_waiting_write() {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, 10s, [&] { return waiting_ > 0; });
  }
  bool a_write_waits() {
    std::lock_guard lock(mutex_);
    return waiting_ > 0;
  }
  int writes_of(const std::string& name) {
    std::lock_guard lock(mutex_);
    int n = 0;
    for (const auto& w : writes) n += w.first == name ? 1 : 0;
    return n;
  }
  std::vector<std::pair<std::string, std::string>> writes;  // (file name, text), in order

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool closed_ = false;
  int waiting_ = 0;
  PosixFileWriter real_{SyncMode::None};
};

// tasks.xml cannot be written once `full` is set.
class FullDiskWriter final : public FileWriter {
 public:
  using FileWriter::write_atomic;
  WriteResult write_atomic(const std::string& path, std::string_view content,
                           mode_t mode) override {
    if (full && path.ends_with("tasks.xml")) {
      return {false, path + ": cannot write: " + std::strerror(ENOSPC)};
    }
    return real.write_atomic(path, content, mode);
  }
  std::atomic<bool> full = false;
  PosixFileWriter real{SyncMode::None};
};

OutputWriteThread::Text text(const char* s) { return std::make_shared<const std::string>(s); }

TEST(OutputWriteThread, TheNewestTextOfAFileWinsOverThoseThatCameWhileTheWriterWasBusy) {
  TempDir tmp;
  GateWriter writer;
  OutputWriteThread thread(writer);
  writer.close();
  thread.submit(tmp / "a.xml", text("a1"));
  ASSERT_TRUE(writer.wait_for_a_waiting_write());
  thread.submit(tmp / "a.xml", text("a2"));
  thread.submit(tmp / "b.xml", text("b1"));
  thread.submit(tmp / "a.xml", text("a3"));
  writer.open();
  std::string error;
  ASSERT_TRUE(thread.flush(error)) << error;
  const std::vector<std::pair<std::string, std::string>> expected{
      {"a.xml", "a1"}, {"a.xml", "a3"}, {"b.xml", "b1"}};
  EXPECT_EQ(writer.writes, expected) << "a2 was written, or a3 was not";
  EXPECT_EQ(read_file(tmp / "a.xml"), "a3");
  EXPECT_EQ(read_file(tmp / "b.xml"), "b1");
}

TEST(OutputWriteThread, KeepsTheFirstFailureAndWritesNothingAfterIt) {
  TempDir tmp;
  FullDiskWriter writer;
  writer.full = true;
  OutputWriteThread thread(writer);
  thread.submit(tmp / "tasks.xml", text("t"));
  std::string error;
  EXPECT_FALSE(thread.flush(error));
  EXPECT_NE(error.find("tasks.xml: cannot write: No space left on device"), std::string::npos)
      << error;
  thread.submit(tmp / "other.xml", text("o"));
  std::string again;
  EXPECT_FALSE(thread.flush(again));
  EXPECT_FALSE(exists(tmp / "other.xml")) << "a write after the failure";
}

EngineConfig background(const EngineSetup& setup) {
  EngineConfig config = setup.config();
  config.output_writes = OutputWrites::Background;
  return config;
}

TEST(BackgroundOutputs, ASlowWriteDoesNotDelayTheCycleAndTheEndOfTheRunWritesTheLastTexts) {
  TempDir tmp;
  EngineSetup setup{tmp / "rpl", tmp / "out"};
  NullCcs null;
  GateWriter writer;
  auto opened = Engine::open(background(setup), null, writer);
  ASSERT_TRUE(opened.engine) << opened.error;
  Engine& engine = *opened.engine;
  EXPECT_EQ(writer.writes_of("controller.xml"), 1) << "start-up did not write the outputs";
  writer.close();
  publish_rpl(setup.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
  publish_rpl(setup.rpl_dir, 2, rpl({add_visit("B"), add_token("B", "b1")}));
  publish_rpl(setup.rpl_dir, 3, rpl({add_visit("C"), add_token("C", "c1")}));
  std::string error;
  const auto started = std::chrono::steady_clock::now();
  ASSERT_TRUE(engine.run_cycle(error)) << error;
  EXPECT_LT(std::chrono::steady_clock::now() - started, 10s) << "the cycle waited for the write";
  ASSERT_TRUE(writer.wait_for_a_waiting_write());
  ASSERT_TRUE(engine.run_cycle(error)) << error;
  ASSERT_TRUE(engine.run_cycle(error)) << error;
  EXPECT_TRUE(writer.a_write_waits()) << "the cycles waited for the blocked write";
  EXPECT_EQ(engine.next_rpl(), 4);
  writer.open();
  ASSERT_TRUE(engine.finish(error)) << error;
  // Start-up, cycle 0's (blocked), then only the newest: cycle 2's.
  EXPECT_EQ(writer.writes_of("controller.xml"), 3);
  EXPECT_EQ(writer.writes_of("tasks.xml"), 2);
  const std::string controller = read_file(setup.out_dir + "/controller.xml");
  EXPECT_NE(controller.find("\"C\""), std::string::npos) << controller;
  EXPECT_NE(read_file(setup.out_dir + "/tasks.xml").find("c1"), std::string::npos);
  EXPECT_NE(read_file(setup.out_dir + "/tokens.xml").find("c1"), std::string::npos);
}

TEST(BackgroundOutputs, AFailedWriteEndsTheRunAtTheNextCycleWithItsMessage) {
  TempDir tmp;
  EngineSetup setup{tmp / "rpl", tmp / "out"};
  NullCcs null;
  FullDiskWriter writer;
  auto opened = Engine::open(background(setup), null, writer);
  ASSERT_TRUE(opened.engine) << opened.error;
  const std::string before = read_file(setup.out_dir + "/tasks.xml");
  publish_rpl(setup.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
  writer.full = true;
  std::string error;
  ASSERT_TRUE(opened.engine->run_cycle(error)) << "the cycle waited for its write: " << error;
  // The write fails on the writer thread; the first cycle that starts after it ends the run
  // before doing anything.
  bool ended = false;
  for (auto deadline = std::chrono::steady_clock::now() + 10s;
       std::chrono::steady_clock::now() < deadline;) {
    const std::int64_t next = opened.engine->next_cycle();
    if (!opened.engine->run_cycle(error)) {
      ended = true;
      EXPECT_EQ(opened.engine->next_cycle(), next) << "the failed cycle ran";
      break;
    }
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(ended);
  EXPECT_NE(error.find("tasks.xml: cannot write: No space left on device"), std::string::npos)
      << error;
  EXPECT_EQ(read_file(setup.out_dir + "/tasks.xml"), before);
  // The cycle was committed: a restart with space again writes the outputs from the journal.
  opened.engine.reset();
  writer.full = false;
  auto again = Engine::open(background(setup), null, writer);
  ASSERT_TRUE(again.engine) << again.error;
  EXPECT_NE(read_file(setup.out_dir + "/tasks.xml").find("a1"), std::string::npos);
}

}  // namespace
}  // namespace csl::runtime
