// Durability: the journal, recovery by replay, locks, and output failures.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>

#include "runtime/core/debug_serialize.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;

// Writes like PosixFileWriter until told to fail, then reports ENOSPC for `victim`.
class FullDiskWriter final : public FileWriter {
 public:
  using FileWriter::write_atomic;
  WriteResult write_atomic(const std::string& path, std::string_view content,
                           mode_t mode) override {
    if (full && path.ends_with(victim)) {
      return {false, path + ": cannot write: " + std::strerror(ENOSPC)};
    }
    return real.write_atomic(path, content, mode);
  }
  bool full = false;
  std::string victim = "tasks.xml";
  PosixFileWriter real;
};

struct BusyRun {
  explicit BusyRun(TempDir& tmp, const std::string& name, bool sync = false)
      : setup{tmp / (name + "-rpl"), tmp / (name + "-out"), sync},
        writer(sync ? SyncMode::Full : SyncMode::None) {
    std::filesystem::create_directories(setup.rpl_dir);
    auto files = busy_scenario(24);
    for (std::size_t i = 0; i < files.size(); ++i) {
      publish_rpl(setup.rpl_dir, static_cast<int>(i + 1), files[i]);
    }
  }
  void open() {
    ccs = make_test_ccs(kBusyCcsScript);
    auto opened = Engine::open(setup.config(), *ccs, writer);
    ASSERT_TRUE(opened.engine) << opened.error;
    engine = std::move(opened.engine);
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) {
      std::string error;
      ASSERT_TRUE(engine->run_cycle(error)) << error;
    }
  }
  std::string out(const char* name) const { return read_file(setup.out_dir + "/" + name); }

  EngineSetup setup;
  PosixFileWriter writer;
  std::unique_ptr<TestCcs> ccs;
  std::unique_ptr<Engine> engine;
};

TEST(Durability, RestartRecoversTheSameControllerTokensAndTasks) {
  TempDir tmp;
  BusyRun straight(tmp, "a");
  straight.open();
  straight.cycles(60);
  std::string error;
  ASSERT_TRUE(straight.engine->finish(error)) << error;

  BusyRun interrupted(tmp, "b");
  for (int stop : {7, 23, 24, 41}) {
    interrupted.open();
    interrupted.cycles(stop - static_cast<int>(interrupted.engine->next_cycle()));
    interrupted.engine.reset();  // as if it stopped here; every cycle was committed
  }
  interrupted.open();
  EXPECT_TRUE(interrupted.engine->recovered());
  interrupted.cycles(60 - static_cast<int>(interrupted.engine->next_cycle()));
  ASSERT_TRUE(interrupted.engine->finish(error)) << error;

  EXPECT_EQ(debug_serialize(interrupted.engine->state()),
            debug_serialize(straight.engine->state()));
  for (const char* name : {"controller.xml", "tasks.xml", "tokens.xml", "resources.xml"}) {
    EXPECT_EQ(interrupted.out(name), straight.out(name)) << name;
  }
  // No file applied twice or skipped.
  EXPECT_EQ(journal_rows(interrupted.setup.out_dir, "SELECT count(*), min(number), max(number), "
                                                    "count(DISTINCT number) FROM patches"),
            std::vector<std::string>{"24|1|24|24"});
  EXPECT_EQ(journal_rows(interrupted.setup.out_dir,
                         "SELECT count(*) FROM patches WHERE outcome = 'rejected'"),
            std::vector<std::string>{"4"});
  EXPECT_GT(straight.engine->status().firings, 10);
}

TEST(Durability, ThirdPartyEditOfAnAppliedFileDoesNotChangeRecovery) {
  TempDir tmp;
  BusyRun run(tmp, "a", /*sync=*/true);  // the production setting, fsync and all
  run.open();
  run.cycles(10);
  const std::string before = debug_serialize(run.engine->state());
  run.engine.reset();
  // The journal holds the applied text; the folder's copy no longer matters.
  write_file(run.setup.rpl_dir + "/1.xml", "garbage");
  run.open();
  EXPECT_EQ(debug_serialize(run.engine->state()), before);
  EXPECT_EQ(run.engine->next_rpl(), 11);
}

TEST(Durability, SecondEngineOnTheSameOutIsRefused) {
  TempDir tmp;
  BusyRun run(tmp, "a");
  run.open();
  NullCcs null;
  PosixFileWriter writer{SyncMode::None};
  auto second = Engine::open(run.setup.config(), null, writer);
  EXPECT_FALSE(second.engine);
  EXPECT_NE(second.error.find(run.setup.out_dir + ": locked by another engine"), std::string::npos)
      << second.error;
}

TEST(Durability, SecondEngineOnTheSameRplFolderIsRefused) {
  TempDir tmp;
  BusyRun run(tmp, "a");
  run.open();
  NullCcs null;
  PosixFileWriter writer{SyncMode::None};
  EngineConfig other = run.setup.config();
  other.out_dir = tmp / "other-out";
  auto second = Engine::open(other, null, writer);
  EXPECT_FALSE(second.engine);
  EXPECT_NE(second.error.find(run.setup.rpl_dir + ": locked by another engine"), std::string::npos)
      << second.error;
}

TEST(Durability, OutUnderARegularFileIsAClearError) {
  TempDir tmp;
  write_file(tmp / "file", "x");
  NullCcs null;
  PosixFileWriter writer{SyncMode::None};
  EngineSetup setup{tmp / "rpl", tmp / "file/out"};
  auto opened = Engine::open(setup.config(), null, writer);
  EXPECT_FALSE(opened.engine);
  EXPECT_NE(opened.error.find("--out"), std::string::npos) << opened.error;
  EXPECT_NE(opened.error.find("cannot create directory"), std::string::npos) << opened.error;
}

TEST(Durability, FullDiskIsAClearErrorAndNothingIsHalfWritten) {
  TempDir tmp;
  EngineSetup setup{tmp / "rpl", tmp / "out"};
  NullCcs null;
  FullDiskWriter writer;
  auto opened = Engine::open(setup.config(), null, writer);
  ASSERT_TRUE(opened.engine) << opened.error;
  const std::string before = read_file(setup.out_dir + "/tasks.xml");
  publish_rpl(setup.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
  writer.full = true;
  std::string error;
  EXPECT_FALSE(opened.engine->run_cycle(error));
  EXPECT_NE(error.find("tasks.xml: cannot write: No space left on device"), std::string::npos)
      << error;
  EXPECT_EQ(read_file(setup.out_dir + "/tasks.xml"), before);
  // The cycle itself was committed: a restart with space again writes the outputs.
  opened.engine.reset();
  writer.full = false;
  auto again = Engine::open(setup.config(), null, writer);
  ASSERT_TRUE(again.engine) << again.error;
  EXPECT_NE(read_file(setup.out_dir + "/tasks.xml").find("a1"), std::string::npos);
}

TEST(Durability, TheEndOfARunWritesNoOutputAgainSinceEveryCycleLeftThemUpToDate) {
  TempDir tmp;
  EngineSetup setup{tmp / "rpl", tmp / "out"};
  NullCcs null;
  FullDiskWriter writer;
  auto opened = Engine::open(setup.config(), null, writer);
  ASSERT_TRUE(opened.engine) << opened.error;
  publish_rpl(setup.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
  std::string error;
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(opened.engine->run_cycle(error)) << error;
  const std::string tasks = read_file(setup.out_dir + "/tasks.xml");
  EXPECT_NE(tasks.find("a1"), std::string::npos);
  // Any write now fails: the idle cycles' tasks.xml (a later send_time, the same tasks)
  // is not rendered and written again by finish().
  writer.victim = "";
  writer.full = true;
  EXPECT_TRUE(opened.engine->finish(error)) << error;
  EXPECT_EQ(read_file(setup.out_dir + "/tasks.xml"), tasks);
}

TEST(Durability, RestartWithAnotherInitialControllerOrPeriodIsRefused) {
  TempDir tmp;
  write_file(tmp / "a.xml", "<MCL><MISSION mid=\"A\"><TRAVEL DIMENSION=\"0\" "
                            "REFERENCE=\"INERTIAL\"><POINT LAT=\"1\" LON=\"2\"/></TRAVEL>"
                            "</MISSION><TOKEN mid=\"A\" id=\"1\"/></MCL>");
  write_file(tmp / "b.xml", "<MCL/>");
  EngineSetup setup{tmp / "rpl", tmp / "out"};
  NullCcs null;
  PosixFileWriter writer{SyncMode::None};
  EngineConfig config = setup.config();
  config.initial_path = tmp / "a.xml";
  { ASSERT_TRUE(Engine::open(config, null, writer).engine); }

  config.initial_path = tmp / "b.xml";
  auto other = Engine::open(config, null, writer);
  EXPECT_FALSE(other.engine);
  EXPECT_NE(other.error.find("another initial controller"), std::string::npos) << other.error;

  config.initial_path.reset();  // without --initial the journal's is used
  auto same = Engine::open(config, null, writer);
  ASSERT_TRUE(same.engine) << same.error;
  EXPECT_EQ(same.engine->state().task_count(), 1u);
  same.engine.reset();

  config.period = 0.5;
  auto slower = Engine::open(config, null, writer);
  EXPECT_FALSE(slower.engine);
  EXPECT_NE(slower.error.find("--period 0.25"), std::string::npos) << slower.error;
}

TEST(Durability, InvalidInitialControllerIsReportedWithItsLocation) {
  TempDir tmp;
  write_file(tmp / "bad.xml", "<MCL>\n<TOKEN mid=\"nowhere\" id=\"1\"/>\n</MCL>\n");
  EngineSetup setup{tmp / "rpl", tmp / "out"};
  NullCcs null;
  PosixFileWriter writer{SyncMode::None};
  EngineConfig config = setup.config();
  config.initial_path = tmp / "bad.xml";
  auto opened = Engine::open(config, null, writer);
  EXPECT_FALSE(opened.engine);
  EXPECT_NE(opened.error.find("bad.xml:2"), std::string::npos) << opened.error;
}

}  // namespace
}  // namespace csl::runtime
