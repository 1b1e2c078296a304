// The Publisher cycle (docs/SEMANTICS.md section 6) and the clock rules of section 4,
// through the Engine on real folders.
#include <gtest/gtest.h>

#include "runtime/core/debug_serialize.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;

class PublisherCycle : public ::testing::Test {
 protected:
  void SetUp() override { setup_ = {tmp_ / "rpl", tmp_ / "out"}; }

  Engine& open(CcsPort* port = nullptr) {
    auto opened = Engine::open(setup_.config(), port ? *port : null_, writer_);
    EXPECT_TRUE(opened.engine) << opened.error;
    engine_ = std::move(opened.engine);
    return *engine_;
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) {
      std::string error;
      ASSERT_TRUE(engine_->run_cycle(error)) << error;
    }
  }
  std::string rpl_dir() const { return setup_.rpl_dir; }

  TempDir tmp_;
  EngineSetup setup_;
  NullCcs null_;
  PosixFileWriter writer_{SyncMode::None};
  std::unique_ptr<Engine> engine_;
};

TEST_F(PublisherCycle, FilesAreTakenInFolderOrder) {
  open();
  publish_rpl(rpl_dir(), 2, rpl({add_token("A", "a2")}));
  publish_rpl(rpl_dir(), 1, rpl({add_visit("A"), add_token("A", "a1")}));
  publish_rpl(rpl_dir(), 3, rpl({add_token("A", "a3")}));
  cycles(3);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, outcome, cycle FROM patches"),
            (std::vector<std::string>{"1|applied|0", "2|applied|1", "3|applied|2"}));
  EXPECT_EQ(engine_->state().task_count(), 3u);
}

TEST_F(PublisherCycle, EveryCycleIsTimed) {
  open();
  EXPECT_EQ(engine_->cycle_times().count, 0);
  cycles(5);
  const CycleTimes t = engine_->cycle_times();
  EXPECT_EQ(t.count, 5);
  EXPECT_GT(t.max, 0);
  EXPECT_LE(t.p50, t.max);
  EXPECT_LE(t.p99, t.max);
  const CycleTimes cpu = engine_->cycle_cpu_times();
  EXPECT_EQ(cpu.count, 5) << "every cycle's CPU time is recorded too";
  EXPECT_GT(cpu.total, 0);
  // The thread cannot use more CPU than the wall-clock time passed (1 ms of slack for
  // the two clocks' granularity).
  EXPECT_LE(cpu.total, t.total + 1e-3);
}

TEST_F(PublisherCycle, AtMostOneFilePerCycle) {
  open();
  publish_rpl(rpl_dir(), 1, rpl({add_visit("A")}));
  publish_rpl(rpl_dir(), 2, rpl({add_visit("B")}));
  publish_rpl(rpl_dir(), 3, rpl({add_visit("C")}));
  cycles(1);
  EXPECT_EQ(engine_->next_rpl(), 2);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT count(*) FROM patches"),
            std::vector<std::string>{"1"});
  cycles(2);
  EXPECT_EQ(engine_->next_rpl(), 4);
}

TEST_F(PublisherCycle, TmpFileIsIgnoredUntilRenamed) {
  open();
  write_file(rpl_dir() + "/1.xml.tmp", rpl({add_visit("A")}));
  cycles(3);
  EXPECT_EQ(engine_->next_rpl(), 1);
  std::filesystem::rename(rpl_dir() + "/1.xml.tmp", rpl_dir() + "/1.xml");
  cycles(1);
  EXPECT_EQ(engine_->next_rpl(), 2);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, cycle FROM patches"),
            std::vector<std::string>{"1|3"});
}

TEST_F(PublisherCycle, RejectedFileGetsDiagnosticsBesideItAndDoesNotBlock) {
  open();
  publish_rpl(rpl_dir(), 1, "<RPL>\n  <ADD_ACTION>\n</RPL>\n");  // not well-formed
  publish_rpl(rpl_dir(), 2, rpl({add_visit("A")}));
  cycles(2);
  const std::string rejection = read_file(rpl_dir() + "/1.xml.rejected.txt");
  EXPECT_NE(rejection.find("1.xml rejected in cycle 0"), std::string::npos) << rejection;
  EXPECT_NE(rejection.find(rpl_dir() + "/1.xml:3:"), std::string::npos) << rejection;
  EXPECT_NE(rejection.find("error:"), std::string::npos) << rejection;
  EXPECT_FALSE(exists(rpl_dir() + "/2.xml.rejected.txt"));
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, outcome FROM patches"),
            (std::vector<std::string>{"1|rejected", "2|applied"}));
  auto diagnostics = journal_rows(setup_.out_dir, "SELECT diagnostics FROM patches WHERE number=1");
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_NE(diagnostics[0].find("error:"), std::string::npos);
}

TEST_F(PublisherCycle, SkippedNumberIsWaitedForAndReported) {
  open();
  publish_rpl(rpl_dir(), 1, rpl({add_visit("A")}));
  publish_rpl(rpl_dir(), 3, rpl({add_visit("C")}));
  cycles(4);  // cycles 0..3; status() scans the folder once per second of run time
  EXPECT_EQ(engine_->next_rpl(), 2);
  cycles(1);  // cycle 4: t = 1 s
  EngineStatus status = engine_->status();
  ASSERT_TRUE(status.later_present.has_value());
  EXPECT_EQ(*status.later_present, 3);
  EXPECT_NE(format_status(status).find("waiting for 2.xml (3.xml present)"), std::string::npos);
  publish_rpl(rpl_dir(), 2, rpl({add_visit("B")}));
  cycles(2);
  EXPECT_EQ(engine_->next_rpl(), 4);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, cycle FROM patches"),
            (std::vector<std::string>{"1|0", "2|5", "3|6"}));
}

TEST_F(PublisherCycle, PatchFailingAtItsThirdOfFiveCommandsChangesNothing) {
  open();
  publish_rpl(rpl_dir(), 1, rpl({add_visit("A"), add_token("A", "a1")}));
  cycles(1);
  const std::string before = debug_serialize(engine_->state());
  publish_rpl(rpl_dir(), 2,
              rpl({add_visit("B"), add_token("B", "b1"), add_token("Nowhere", "x1"),
                   add_visit("C"), delete_element("A", "MISSION")}));
  cycles(1);
  EXPECT_EQ(debug_serialize(engine_->state()), before);
  EXPECT_EQ(task_status(engine_->state(), "a1"), "todo");
  EXPECT_EQ(journal_rows(setup_.out_dir,
                         "SELECT outcome, failed_command FROM patches WHERE number = 2"),
            std::vector<std::string>{"rejected|3"});
  const std::string rejection = read_file(rpl_dir() + "/2.xml.rejected.txt");
  EXPECT_NE(rejection.find("command 3"), std::string::npos) << rejection;
}

TEST_F(PublisherCycle, UnreadableFileIsRejectedWithAReason) {
  open();
  std::filesystem::create_directory(rpl_dir() + "/1.xml");
  publish_rpl(rpl_dir(), 2, rpl({add_visit("A")}));
  cycles(2);
  EXPECT_NE(read_file(rpl_dir() + "/1.xml.rejected.txt").find("is a directory, not a file"),
            std::string::npos);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT hash, text FROM patches WHERE number = 1"),
            std::vector<std::string>{"|NULL"});
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, outcome FROM patches"),
            (std::vector<std::string>{"1|rejected", "2|applied"}));
}

TEST_F(PublisherCycle, UntilRunsEveryCycleWithTimeAtMostS) {
  open();
  SimulatedClock clock;
  std::vector<double> times;
  std::string error;
  ASSERT_TRUE(engine_->run(clock, last_cycle_until(2.0, 0.25), nullptr,
                           [&](const EngineStatus& s) { times.push_back(s.time); }, error))
      << error;
  ASSERT_EQ(times.size(), 9u);
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_EQ(times.back(), 2.0);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT next_cycle FROM progress"),
            std::vector<std::string>{"9"});
}

TEST_F(PublisherCycle, PatchCountsAsAddedAtTheCyclesTime) {
  open();
  cycles(3);  // t = 0, 0.25, 0.5: the file arrives before cycle 3 (t = 0.75)
  publish_rpl(rpl_dir(), 1,
              rpl({add_visit("A"), add_token("A", "a1"), add_transition("T"),
                   add_iarc("I", "A", "T", "", 1.0), add_oarc("O", "T", "A")}));
  cycles(10);
  // The timer holds at now - 0.75 >= 1: first at cycle 7 (t = 1.75).
  auto firings = journal_rows(setup_.out_dir, "SELECT cycle, time, transition FROM firings");
  ASSERT_FALSE(firings.empty());
  EXPECT_EQ(firings[0], "7|1.75|T");
}

TEST_F(PublisherCycle, AtMostOneFiringPerCycleByDefault) {
  open();
  publish_rpl(rpl_dir(), 1,
              rpl({add_visit("A"), add_token("A", "a1"), add_visit("B"), add_token("B", "b1"),
                   add_transition("TA"), add_iarc("IA", "A", "TA", "todo"),
                   add_transition("TB"), add_iarc("IB", "B", "TB", "todo")}));
  cycles(2);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT cycle, transition FROM firings"),
            (std::vector<std::string>{"0|TA", "1|TB"}));
}

TEST_F(PublisherCycle, MaxFiringsSettingAllowsMorePerCycle) {
  EngineConfig config = setup_.config();
  config.max_firings = 2;
  auto opened = Engine::open(config, null_, writer_);
  ASSERT_TRUE(opened.engine) << opened.error;
  engine_ = std::move(opened.engine);
  publish_rpl(rpl_dir(), 1,
              rpl({add_visit("A"), add_token("A", "a1"), add_visit("B"), add_token("B", "b1"),
                   add_transition("TA"), add_iarc("IA", "A", "TA", "todo"),
                   add_transition("TB"), add_iarc("IB", "B", "TB", "todo")}));
  cycles(1);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT cycle, transition FROM firings"),
            (std::vector<std::string>{"0|TA", "0|TB"}));
}

TEST_F(PublisherCycle, CcsReportIsTakenInAndJournaledAsTaskHistory) {
  auto ccs = make_test_ccs("at 0.5 assign a1 uav1\nat 1 done a1\n");
  open(ccs.get());
  publish_rpl(rpl_dir(), 1, rpl({add_visit("A"), add_token("A", "a1")}));
  cycles(5);
  EXPECT_EQ(task_status(engine_->state(), "a1"), "done");
  EXPECT_EQ(journal_rows(setup_.out_dir,
                         "SELECT cycle, task, from_status, to_status, agent, cause "
                         "FROM task_events ORDER BY seq"),
            (std::vector<std::string>{"0|a1|NULL|todo||patch", "2|a1|todo|assigned|uav1|ccs",
                                      "4|a1|assigned|done|uav1|ccs"}));
  EngineStatus s = engine_->status();
  EXPECT_EQ(s.count(ir::TaskStatus::Done), 1);
  EXPECT_EQ(s.count(ir::TaskStatus::Todo), 0);
  EXPECT_NE(read_file(setup_.out_dir + "/tasks.xml").find("status=\"done\""), std::string::npos);
}

TEST_F(PublisherCycle, OutputsAreRefreshedWhenSomethingChanged) {
  open();
  EXPECT_NE(read_file(setup_.out_dir + "/controller.xml").find("<MCL"), std::string::npos);
  publish_rpl(rpl_dir(), 1, rpl({add_visit("A"), add_token("A", "a1")}));
  cycles(1);
  EXPECT_NE(read_file(setup_.out_dir + "/controller.xml").find("mid=\"A\""), std::string::npos);
  EXPECT_NE(read_file(setup_.out_dir + "/tokens.xml").find("id=\"a1\""), std::string::npos);
  EXPECT_NE(read_file(setup_.out_dir + "/tasks.xml").find("id=\"a1\""), std::string::npos);
  EXPECT_TRUE(exists(setup_.out_dir + "/resources.xml"));
  for (const char* name : {"controller.xml", "tasks.xml", "tokens.xml", "resources.xml"}) {
    EXPECT_FALSE(exists(setup_.out_dir + "/" + name + ".tmp")) << name;
  }
}

}  // namespace
}  // namespace csl::runtime
