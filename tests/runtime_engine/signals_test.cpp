// External signals through the engine (docs/SEMANTICS.md section 10, docs/ENGINE.md
// "Signals"): the signals folder, the journal, recovery.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "runtime/core/debug_serialize.h"
#include "runtime/core/export.h"
#include "runtime/engine/signal_folder.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;

// Search until the truck is seen, then look at it where it was seen.
constexpr const char* kSearchAndLook = R"(mcl {
  transition seen;
  iarc a: Search -> seen when signal truck remove one clear;
  oarc o: seen -> Look;
  mission Search = sweep area (35.705, -120.785) (35.705, -120.775) (35.712, -120.775) width 100;
  mission Look = visit point at signal truck;
  token 1 in Search;
}
)";

class Signals : public ::testing::Test {
 protected:
  void SetUp() override {
    setup_ = {tmp_ / "rpl", tmp_ / "out"};
    std::filesystem::create_directories(signals_dir());
  }
  std::string signals_dir() const { return default_signals_dir(setup_.rpl_dir); }

  // Writes DIR/NAME by the folder protocol: NAME.tmp, then rename.
  void signal_file(const std::string& name, const std::string& text) const {
    const std::string path = (std::filesystem::path(signals_dir()) / name).string();
    write_file(path + ".tmp", text);
    std::filesystem::rename(path + ".tmp", path);
  }

  Engine& open(const char* controller = nullptr) {
    engine_.reset();  // a restart: the old engine goes first, then its sources
    folder_ = std::make_unique<SignalFolder>(signals_dir(), writer_, 64 * 1024, &log_);
    EngineConfig config = setup_.config();
    if (controller != nullptr) {
      write_file(tmp_ / "controller.csl", controller);
      config.initial_path = tmp_ / "controller.csl";
    }
    config.signal_sources = {folder_.get()};
    config.max_signals = max_signals_;
    auto opened = Engine::open(config, null_, writer_);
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
  std::vector<std::string> signal_rows() const {
    return journal_rows(setup_.out_dir,
                        "SELECT cycle, name, value, coalesce(lat, '-'), coalesce(lon, '-'), source, "
                        "cause, changed FROM signals ORDER BY seq");
  }

  std::size_t max_signals_ = EngineConfig{}.max_signals;
  TempDir tmp_;
  EngineSetup setup_;
  NullCcs null_;
  PosixFileWriter writer_{SyncMode::None};
  std::ostringstream log_;  // the folder's refusals
  std::unique_ptr<SignalFolder> folder_;
  std::unique_ptr<Engine> engine_;
};

TEST_F(Signals, TheSignalsFolderIsTheRplFoldersSiblingNamedAfterIt) {
  EXPECT_EQ(default_signals_dir("run/rpl"), "run/rpl.signals");
  EXPECT_EQ(default_signals_dir("run/rpl/"), "run/rpl.signals");
}

TEST_F(Signals, ASignalSetBeforeTheEngineStartsFiresInTheFirstCycleAndPlacesTheTask) {
  signal_file("truck.json", R"({"value": true, "lat": 35.708, "lon": -120.78})");
  open(kSearchAndLook);
  cycles(1);
  const CslState& state = engine_->state();
  ASSERT_EQ(state.task_count(), 2u);
  const TaskEntry& look = state.task(TaskId(1));
  EXPECT_EQ(look.mission_id, "Look");
  ASSERT_TRUE(look.placed_at);
  EXPECT_DOUBLE_EQ(look.placed_at->lat, 35.708);
  EXPECT_DOUBLE_EQ(look.placed_at->lon, -120.78);
  // The Task_State carries the task's own point.
  const ir::TaskState published = task_state(state, 0);
  ASSERT_TRUE(published.tasks[1].definition);
  ASSERT_EQ(published.tasks[1].definition->points.size(), 1u);
  EXPECT_DOUBLE_EQ(published.tasks[1].definition->points[0].lat, 35.708);
  // Taken in, then cleared by the firing (clear), both journaled.
  EXPECT_FALSE(state.signal_set("truck"));
  EXPECT_EQ(signal_rows(), (std::vector<std::string>{
                               "0|truck|1|35.708|-120.78|folder|input|1",
                               "0|truck|0|35.708|-120.78|firing seen|firing|1"}));
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT transition FROM firings"),
            std::vector<std::string>{"seen"});
  // One firing per sighting: nothing more happens while the file stays as it is.
  cycles(3);
  EXPECT_EQ(state.task_count(), 2u);
}

TEST_F(Signals, ASignalSetTwiceKeepsTheLastPointAndEachChangeIsJournaled) {
  open();
  signal_file("truck.json", R"({"value": true, "lat": 35.7, "lon": -120.7})");
  cycles(1);
  signal_file("truck.json", R"({"value": true, "lat": 35.71, "lon": -120.71})");
  cycles(1);
  const SignalValue* s = engine_->state().signal("truck");
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->set);
  ASSERT_TRUE(s->point);
  EXPECT_DOUBLE_EQ(s->point->lat, 35.71);
  EXPECT_EQ(s->source, "folder");
  EXPECT_EQ(signal_rows(), (std::vector<std::string>{"0|truck|1|35.7|-120.7|folder|input|1",
                                                     "1|truck|1|35.71|-120.71|folder|input|1"}));
}

TEST_F(Signals, ANewSignalPastTheMaxSignalsOptionIsRefusedAndTheKnownOnesStillChange) {
  max_signals_ = 2;
  open();
  signal_file("a.json", R"({"value": true})");
  signal_file("b.json", R"({"value": true})");
  signal_file("c.json", R"({"value": true})");
  cycles(1);
  EXPECT_EQ(engine_->state().signals().size(), 2u);
  EXPECT_THAT(engine_->status().event, ::testing::HasSubstr("past --max-signals 2"));
  const std::string known = engine_->state().signals().begin()->first;
  signal_file(known + ".json", R"({"value": false})");
  cycles(1);
  EXPECT_FALSE(engine_->state().signal(known)->set);
  EXPECT_EQ(engine_->state().signals().size(), 2u);
}

TEST_F(Signals, ClearingASignalKeepsItsPointAndAnXmlFileWorksLikeJson) {
  open();
  signal_file("truck.xml", R"(<SIGNAL value="true" lat="35.7" lon="-120.7"/>)");
  cycles(1);
  EXPECT_TRUE(engine_->state().signal_set("truck"));
  signal_file("truck.json", R"({"value": false})");
  cycles(1);
  const SignalValue* s = engine_->state().signal("truck");
  ASSERT_NE(s, nullptr);
  EXPECT_FALSE(s->set);
  ASSERT_TRUE(s->point);  // the last point stays
  EXPECT_DOUBLE_EQ(s->point->lat, 35.7);
  EXPECT_EQ(signal_rows().size(), 2u);
}

TEST_F(Signals, AFileWithACoordinateOutOfRangeIsRefusedWithItsReasonBesideItAndOnceOnTheLog) {
  open();
  signal_file("truck.json", R"({"value": true, "lat": 1e999, "lon": 0})");
  signal_file("car.json", R"({"value": true, "lat": 91, "lon": 0})");
  signal_file("van.json", R"({"value": yes})");
  cycles(2);
  EXPECT_EQ(engine_->state().signal("truck"), nullptr);
  EXPECT_EQ(engine_->state().signal("car"), nullptr);
  EXPECT_EQ(engine_->state().signal("van"), nullptr);
  EXPECT_TRUE(signal_rows().empty());
  EXPECT_NE(read_file(signals_dir() + "/car.json.rejected.txt").find("[-90, 90]"), std::string::npos);
  EXPECT_TRUE(exists(signals_dir() + "/truck.json.rejected.txt"));
  EXPECT_TRUE(exists(signals_dir() + "/van.json.rejected.txt"));
  const std::string log = log_.str();
  EXPECT_NE(log.find("car.json: "), std::string::npos) << log;
  EXPECT_NE(log.find("[-90, 90]"), std::string::npos) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 3) << log;  // two cycles, each file once
}

TEST_F(Signals, ASymbolicLinkInTheSignalsFolderIsRefusedUnread) {
  write_file(tmp_ / "elsewhere.json", R"({"value": true})");
  ASSERT_EQ(::symlink((tmp_ / "elsewhere.json").c_str(), (signals_dir() + "/truck.json").c_str()), 0);
  open();
  cycles(1);
  EXPECT_EQ(engine_->state().signal("truck"), nullptr);
  EXPECT_NE(read_file(signals_dir() + "/truck.json.rejected.txt").find("symbolic link"),
            std::string::npos);
}

TEST_F(Signals, ARestartReplaysTheSignalsAndDoesNotReadTheSameFileAgain) {
  signal_file("truck.json", R"({"value": true, "lat": 35.708, "lon": -120.78})");
  signal_file("other.json", R"({"value": true})");
  open(kSearchAndLook);
  cycles(3);
  const std::string before = debug_serialize(engine_->state());
  const std::size_t rows = signal_rows().size();
  open(kSearchAndLook);
  EXPECT_TRUE(engine_->recovered());
  EXPECT_EQ(debug_serialize(engine_->state()), before);
  cycles(2);
  // truck was cleared by the firing; its file, unchanged, does not raise it again.
  EXPECT_FALSE(engine_->state().signal_set("truck"));
  EXPECT_EQ(signal_rows().size(), rows);
  EXPECT_EQ(engine_->state().task_count(), 2u);
}

TEST(SignalsJournal, AVersion2JournalFromBeforeSignalsGetsTheTableWhenOpenedAndResumes) {
  TempDir tmp;
  EngineSetup setup{tmp / "rpl", tmp / "out"};
  NullCcs port;
  PosixFileWriter writer{SyncMode::None};
  {
    auto opened = Engine::open(setup.config(), port, writer);
    ASSERT_TRUE(opened.engine) << opened.error;
    std::string error;
    ASSERT_TRUE(opened.engine->run_cycle(error)) << error;
    ASSERT_TRUE(opened.engine->journal().database().exec("DROP TABLE signals"));
  }
  auto opened = Engine::open(setup.config(), port, writer);
  ASSERT_TRUE(opened.engine) << opened.error;
  EXPECT_TRUE(opened.engine->recovered());
  EXPECT_EQ(journal_rows(setup.out_dir, "SELECT COUNT(*) FROM signals"), std::vector<std::string>{"0"});
  EXPECT_EQ(journal_rows(setup.out_dir, "SELECT value FROM meta WHERE key = 'schema_version'"),
            std::vector<std::string>{"2"});
}

}  // namespace
}  // namespace csl::runtime
