// Timed patches (runtime/engine/timed_patches.h): written into the RPL folder by the run
// loop, each exactly once across any number of restarts.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/runtime_engine/engine_fixture.h"
#include "runtime/engine/ccs_port.h"

namespace csl::runtime {
namespace {

using namespace testing;

class TimedPatchRun : public ::testing::Test {
 protected:
  void SetUp() override {
    setup_ = {tmp_ / "rpl", tmp_ / "out"};
    patches_ = {TimedPatch{0.5, "a.xml", rpl({add_visit("A"), add_token("A", "a1")})},
                TimedPatch{1.0, "b.xml", rpl({add_token("A", "a2")})}};
  }
  EngineConfig config() const {
    EngineConfig c = setup_.config();
    c.timed_patches = patches_;
    return c;
  }
  Engine::OpenResult open(const EngineConfig& c) { return Engine::open(c, null_, writer_); }
  void run(Engine& engine, int n) {
    for (int i = 0; i < n; ++i) {
      std::string error;
      ASSERT_TRUE(engine.run_cycle(error)) << error;
    }
  }
  std::vector<std::string> folder() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(setup_.rpl_dir)) {
      names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  TempDir tmp_;
  EngineSetup setup_;
  std::vector<TimedPatch> patches_;
  runtime::NullCcs null_;
  PosixFileWriter writer_{SyncMode::None};
};

TEST_F(TimedPatchRun, EachIsWrittenInItsCycleAndReadInTheNext) {
  auto opened = open(config());
  ASSERT_TRUE(opened.engine) << opened.error;
  run(*opened.engine, 3);  // cycles 0, 1, 2: a.xml falls due at 0.5
  EXPECT_EQ(folder(), std::vector<std::string>{"1.xml"});
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT idx, number, source, cycle FROM submissions"),
            std::vector<std::string>{"0|1|a.xml|2"});
  run(*opened.engine, 1);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, outcome, cycle FROM patches"),
            std::vector<std::string>{"1|applied|3"});
}

TEST_F(TimedPatchRun, EachIsSubmittedOnceAcrossRestarts) {
  for (int start = 0; start < 3; ++start) {
    auto opened = open(config());
    ASSERT_TRUE(opened.engine) << opened.error;
    run(*opened.engine, 3);
  }
  EXPECT_EQ(folder(), (std::vector<std::string>{"1.xml", "2.xml"}));
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, outcome FROM patches"),
            (std::vector<std::string>{"1|applied", "2|applied"}));
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT count(*) FROM submissions"),
            std::vector<std::string>{"2"});
}

TEST_F(TimedPatchRun, OneJournaledButNotWrittenBeforeACrashIsWrittenOnRestart) {
  {
    auto opened = open(config());
    ASSERT_TRUE(opened.engine) << opened.error;
    run(*opened.engine, 3);
  }
  // As if the engine died between the commit of cycle 2 and the write of 1.xml.
  std::filesystem::remove(setup_.rpl_dir + "/1.xml");
  auto opened = open(config());
  ASSERT_TRUE(opened.engine) << opened.error;
  EXPECT_EQ(folder(), std::vector<std::string>{"1.xml"});
  run(*opened.engine, 3);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, outcome FROM patches"),
            (std::vector<std::string>{"1|applied", "2|applied"}));
}

TEST_F(TimedPatchRun, NumbersFollowTheFilesAlreadyInTheFolder) {
  std::filesystem::create_directories(setup_.rpl_dir);
  publish_rpl(setup_.rpl_dir, 1, rpl({add_visit("B")}));
  publish_rpl(setup_.rpl_dir, 2, rpl({add_visit("C")}));
  auto opened = open(config());
  ASSERT_TRUE(opened.engine) << opened.error;
  run(*opened.engine, 6);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT idx, number FROM submissions"),
            (std::vector<std::string>{"0|3", "1|4"}));
}

TEST_F(TimedPatchRun, RestartWithOtherTimedPatchesIsRefused) {
  {
    auto opened = open(config());
    ASSERT_TRUE(opened.engine) << opened.error;
    run(*opened.engine, 3);
  }
  EngineConfig other = config();
  other.timed_patches[0].source = "c.xml";
  auto opened = open(other);
  EXPECT_FALSE(opened.engine);
  EXPECT_NE(opened.error.find("this run was started with other timed patches"),
            std::string::npos)
      << opened.error;
}

TEST_F(TimedPatchRun, APortThatCannotResumeRefusesAJournalWithCommittedCycles) {
  EngineConfig c = config();
  c.port_cannot_resume = "it keeps no state";
  {
    auto opened = open(c);
    ASSERT_TRUE(opened.engine) << opened.error;
    run(*opened.engine, 3);
  }
  auto opened = open(c);
  EXPECT_FALSE(opened.engine);
  EXPECT_NE(opened.error.find("this run already ran to 0.5 s (cycle 2), and its CCS cannot "
                              "resume from the journal (it keeps no state)"),
            std::string::npos)
      << opened.error;
  EXPECT_EQ(folder(), std::vector<std::string>{"1.xml"}) << "nothing submitted again";
}

}  // namespace
}  // namespace csl::runtime
