// The folders are shared with other users' processes: the engine never follows a
// symbolic link it finds there, reads only regular files within the size limit, and
// writes nothing others may read that echoes a patch (docs/ENGINE.md, "The RPL folder").
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "tests/runtime_engine/engine_fixture.h"
#include "runtime/engine/ccs_port.h"

namespace csl::runtime {
namespace {

using namespace testing;

constexpr const char* kSecret = "root:$6$S3CRET-HASH:19000:0:99999:7:::\n";

class FolderSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    setup_ = {tmp_ / "rpl", tmp_ / "out"};
    std::filesystem::create_directories(setup_.rpl_dir);
    std::filesystem::create_directories(setup_.out_dir);
    write_file(tmp_ / "secret", kSecret);
  }
  void link(const std::string& name) {
    std::filesystem::create_symlink(tmp_ / "secret", name);
  }
  std::unique_ptr<Engine> open(EngineConfig config) {
    auto opened = Engine::open(config, null_, writer_);
    EXPECT_TRUE(opened.engine) << opened.error;
    return std::move(opened.engine);
  }
  void cycles(Engine& engine, int n) {
    for (int i = 0; i < n; ++i) {
      std::string error;
      ASSERT_TRUE(engine.run_cycle(error)) << error;
    }
  }

  TempDir tmp_;
  EngineSetup setup_;
  runtime::NullCcs null_;
  PosixFileWriter writer_{SyncMode::None};
};

TEST_F(FolderSafety, APatchThatIsASymlinkIsRejectedAndNothingOfItsTargetIsCopied) {
  link(setup_.rpl_dir + "/1.xml");
  auto engine = open(setup_.config());
  cycles(*engine, 1);
  const std::string rejection = read_file(setup_.rpl_dir + "/1.xml.rejected.txt");
  EXPECT_NE(rejection.find("is a symbolic link"), std::string::npos) << rejection;
  EXPECT_EQ(rejection.find("S3CRET"), std::string::npos) << rejection;
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT outcome, text IS NULL, hash FROM patches"),
            std::vector<std::string>{"rejected|1|"});
  EXPECT_EQ(journal_rows(setup_.out_dir,
                         "SELECT count(*) FROM patches WHERE diagnostics LIKE '%S3CRET%'"),
            std::vector<std::string>{"0"});
}

TEST_F(FolderSafety, LinksPlantedInBothFoldersLeaveTheirTargetsUnchanged) {
  // Every name the engine ever wrote or locked by, and the outputs' old temporaries.
  for (const std::string& name :
       {setup_.rpl_dir + "/.cslrun.lock", setup_.out_dir + "/cslrun.lock",
        setup_.rpl_dir + "/1.xml.rejected.txt.tmp", setup_.rpl_dir + "/1.xml.rejected.txt",
        setup_.out_dir + "/controller.xml.tmp", setup_.out_dir + "/tasks.xml",
        setup_.out_dir + "/tokens.xml.tmp"}) {
    link(name);
  }
  write_file(setup_.rpl_dir + "/1.xml", "<RPL><oops/></RPL>\n");
  auto engine = open(setup_.config());
  cycles(*engine, 2);
  std::string error;
  ASSERT_TRUE(engine->finish(error)) << error;
  EXPECT_EQ(read_file(tmp_ / "secret"), kSecret);
  EXPECT_FALSE(std::filesystem::is_symlink(setup_.rpl_dir + "/1.xml.rejected.txt"));
  EXPECT_FALSE(std::filesystem::is_symlink(setup_.out_dir + "/tasks.xml"));
}

TEST_F(FolderSafety, RejectionFilesAreReadableOnlyByTheEnginesUser) {
  write_file(setup_.rpl_dir + "/1.xml", "<RPL><oops/></RPL>\n");
  auto engine = open(setup_.config());
  cycles(*engine, 1);
  struct stat st {};
  ASSERT_EQ(::stat((setup_.rpl_dir + "/1.xml.rejected.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 077, 0u);
}

TEST_F(FolderSafety, APatchOverTheSizeLimitIsRejectedUnreadAndNotCopiedIntoTheJournal) {
  EngineConfig config = setup_.config();
  config.rpl_limits.max_patch_bytes = 1000;
  std::string big = rpl({add_visit("A")});
  big.insert(big.find("<RPL>") + 5, std::string(2000, ' '));
  write_file(setup_.rpl_dir + "/1.xml", big);
  auto engine = open(config);
  cycles(*engine, 1);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT outcome, text IS NULL FROM patches"),
            std::vector<std::string>{"rejected|1"});
  EXPECT_NE(read_file(setup_.rpl_dir + "/1.xml.rejected.txt").find("file too large"),
            std::string::npos);
}

TEST_F(FolderSafety, ARejectionFileIsCutAtItsLimitAndTheJournalKeepsTheWholeText) {
  EngineConfig config = setup_.config();
  config.rpl_limits.max_rejection_bytes = 150;
  write_file(setup_.rpl_dir + "/1.xml", rpl({delete_element("missing")}));
  auto engine = open(config);
  cycles(*engine, 1);
  const std::string rejection = read_file(setup_.rpl_dir + "/1.xml.rejected.txt");
  EXPECT_TRUE(rejection.starts_with("1.xml rejected in cycle 0")) << rejection;
  EXPECT_NE(rejection.find("more lines ("), std::string::npos) << rejection;
  EXPECT_LT(rejection.size(), 150u + 200u) << rejection;
  const auto diagnostics = journal_rows(setup_.out_dir, "SELECT diagnostics FROM patches");
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_NE(diagnostics[0].find("nothing has id 'missing'"), std::string::npos);
  EXPECT_EQ(rejection.find("nothing has id 'missing'"), std::string::npos) << rejection;
}

}  // namespace
}  // namespace csl::runtime
