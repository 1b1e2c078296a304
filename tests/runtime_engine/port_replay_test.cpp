// A CCS port that resumes by replay (runtime/engine/recovery.h, PortReplay; docs/ENGINE.md
// "Timed patches and restarts"): on a restart the journaled run is replayed through it,
// each report compared with the journal's, and the run goes on from where the port was.
#include <gtest/gtest.h>

#include <filesystem>

#include "runtime/engine/ccs_port.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;

// A deterministic port with state: every second collect reports a Resource_State whose
// latitude counts the collects so far (plus `offset`), and it counts the tasks published.
class CountingPort final : public CcsPort {
 public:
  explicit CountingPort(double offset = 0) : offset_(offset) {}
  void publish(const ir::TaskState& changed) override {
    published += static_cast<int>(changed.tasks.size());
  }
  CcsReport collect() override {
    CcsReport report;
    if (collects++ % 2 == 0) {
      ir::ResourceState resources;
      resources.send_time = 0;
      ir::ResourceRecord r;
      r.agent_id = "uav1";
      r.lat = offset_ + collects;
      resources.resources.push_back(r);
      report.resources = resources;
    }
    return report;
  }
  [[nodiscard]] bool resumes_by_replay() const override { return true; }
  int collects = 0;
  int published = 0;

 private:
  double offset_;
};

class PortReplayRun : public ::testing::Test {
 protected:
  void SetUp() override {
    setup_ = {tmp_ / "rpl", tmp_ / "out"};
    std::filesystem::create_directories(setup_.rpl_dir);
    publish_rpl(setup_.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
  }
  Engine::OpenResult open(CcsPort& port, const EngineConfig& c) {
    return Engine::open(c, port, writer_);
  }
  void run(Engine& engine, int n) {
    for (int i = 0; i < n; ++i) {
      std::string error;
      ASSERT_TRUE(engine.run_cycle(error)) << error;
    }
  }
  EngineConfig config() const {
    EngineConfig c = setup_.config();
    c.port_setup = {{"--seed", "1"}};
    return c;
  }

  TempDir tmp_;
  EngineSetup setup_;
  PosixFileWriter writer_{SyncMode::None};
};

TEST_F(PortReplayRun, ARestartReplaysEveryCommittedCycleThroughThePortAndGoesOnFromThere) {
  {
    CountingPort port;
    auto opened = open(port, config());
    ASSERT_TRUE(opened.engine) << opened.error;
    run(*opened.engine, 5);
    std::string error;
    ASSERT_TRUE(opened.engine->finish(error)) << error;
  }
  CountingPort port;
  auto opened = open(port, config());
  ASSERT_TRUE(opened.engine) << opened.error;
  EXPECT_EQ(port.collects, 5) << "every committed cycle, idle ones too";
  EXPECT_EQ(port.published, 1) << "the task as the live run published it, once";
  EXPECT_EQ(opened.engine->recovery_stats().port_cycles, 5);
  run(*opened.engine, 2);
  EXPECT_EQ(port.published, 1) << "nothing changed since the last publish";
  // Cycle 6 reports as an uninterrupted port's 7th collect: latitude 7.
  EXPECT_EQ(journal_rows(setup_.out_dir,
                         "SELECT cycle, json_extract(report, '$.resources.resources[0].lat') FROM "
                         "ccs_reports WHERE cycle >= 4"),
            (std::vector<std::string>{"4|5.0", "6|7.0"}));
}

TEST_F(PortReplayRun, APortThatReportsOtherwiseOnReplayIsRefused) {
  {
    CountingPort port;
    auto opened = open(port, config());
    ASSERT_TRUE(opened.engine) << opened.error;
    run(*opened.engine, 3);
  }
  CountingPort other(100);
  auto opened = open(other, config());
  EXPECT_FALSE(opened.engine);
  EXPECT_NE(opened.error.find("recovery: the CCS, replayed, reported another report in cycle 0 "
                              "(0 s) where the journal has another report"),
            std::string::npos)
      << opened.error;
}

TEST_F(PortReplayRun, ARestartWithAnotherPortSetupIsRefusedNamingTheOption) {
  {
    CountingPort port;
    auto opened = open(port, config());
    ASSERT_TRUE(opened.engine) << opened.error;
    run(*opened.engine, 3);
  }
  EngineConfig c = config();
  c.port_setup["--seed"] = "2";
  CountingPort port;
  auto opened = open(port, c);
  EXPECT_FALSE(opened.engine);
  EXPECT_NE(opened.error.find("this run's CCS was set up otherwise (--seed differs)"),
            std::string::npos)
      << opened.error;
  EXPECT_EQ(port.collects, 0) << "refused before anything is replayed";
}

}  // namespace
}  // namespace csl::runtime
