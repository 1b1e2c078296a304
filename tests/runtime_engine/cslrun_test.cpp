// cslrun on the command line: options, exit codes (0 ok, 1 runtime error, 2 usage).
#include <gtest/gtest.h>

#include "tests/runtime_engine/child_process.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;

int cslrun(const std::vector<std::string>& args, std::string& output) {
  return run_program(CSLRUN_PATH, args, output);
}

TEST(Cslrun, HelpListsTheOptionsAndExitsZero) {
  std::string out;
  EXPECT_EQ(cslrun({"--help"}, out), 0);
  for (const char* option : {"--initial", "--rpl-dir", "--out", "--period", "--until", "--clock",
                             "--max-firings", "--test-ccs"}) {
    EXPECT_NE(out.find(option), std::string::npos) << option;
  }
}

TEST(Cslrun, UsageErrorsExitTwo) {
  std::string out;
  EXPECT_EQ(cslrun({"--rpl-dir", "a"}, out), 2);
  EXPECT_NE(out.find("--out DIR is required"), std::string::npos) << out;
  EXPECT_EQ(cslrun({"--rpl-dir", "a", "--out", "b", "--period", "-1"}, out), 2);
  EXPECT_EQ(cslrun({"--rpl-dir", "a", "--out", "b", "--clock", "simulated"}, out), 2);
  EXPECT_NE(out.find("needs --until"), std::string::npos) << out;
}

TEST(Cslrun, NumbersOutOfTheirDocumentedRangeAreUsageErrors) {
  std::string out;
  EXPECT_EQ(cslrun({"--out", "b", "--clock", "simulated", "--until", "1e19"}, out), 2);
  EXPECT_NE(out.find("--until 1e19: expected seconds (0 to 1e+09)"), std::string::npos) << out;
  EXPECT_EQ(cslrun({"--out", "b", "--clock", "simulated", "--until", "1", "--period", "1e-300"},
                   out),
            2);
  EXPECT_NE(out.find("--period"), std::string::npos) << out;
  EXPECT_EQ(cslrun({"--out", "b", "--clock", "simulated", "--until", "1", "--max-firings",
                    "99999999999"},
                   out),
            2);
  EXPECT_FALSE(exists("b")) << "nothing is created for a usage error";
}

TEST(Cslrun, UnwritableOutExitsOne) {
  TempDir tmp;
  write_file(tmp / "file", "x");
  std::string out;
  EXPECT_EQ(cslrun({"--rpl-dir", tmp / "rpl", "--out", tmp / "file/out", "--clock", "simulated",
                    "--until", "1"},
                   out),
            1);
  EXPECT_NE(out.find("cannot create directory"), std::string::npos) << out;
}

TEST(Cslrun, BadTestCcsScriptExitsOneWithItsLocation) {
  TempDir tmp;
  write_file(tmp / "ccs.txt", "at 1 explode 3\n");
  std::string out;
  EXPECT_EQ(cslrun({"--rpl-dir", tmp / "rpl", "--out", tmp / "out", "--clock", "simulated",
                    "--until", "1", "--test-ccs", tmp / "ccs.txt"},
                   out),
            1);
  EXPECT_NE(out.find("ccs.txt:1:6: error"), std::string::npos) << out;
}

TEST(Cslrun, SimulatedRunAppliesTheFolderAndReportsProgress) {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "rpl");
  publish_rpl(tmp / "rpl", 1, rpl({add_visit("A"), add_token("A", "a1")}));
  publish_rpl(tmp / "rpl", 3, rpl({add_visit("C")}));
  write_file(tmp / "ccs.txt", "rule assign uav1 after 0.25\nrule done after 0.5\n");
  std::string out;
  ASSERT_EQ(cslrun({"--rpl-dir", tmp / "rpl", "--out", tmp / "out", "--clock", "simulated",
                    "--until", "3", "--test-ccs", tmp / "ccs.txt"},
                   out),
            0)
      << out;
  EXPECT_NE(out.find("applied 1.xml"), std::string::npos) << out;
  EXPECT_NE(out.find("waiting for 2.xml (3.xml present)"), std::string::npos) << out;
  EXPECT_NE(out.find("cycle 12 t=3 s"), std::string::npos) << out;
  EXPECT_NE(read_file(tmp / "out/tasks.xml").find("status=\"done\""), std::string::npos);
  // A second run on the same folders resumes instead of starting over.
  ASSERT_EQ(cslrun({"--rpl-dir", tmp / "rpl", "--out", tmp / "out", "--clock", "simulated",
                    "--until", "4"},
                   out),
            0)
      << out;
  EXPECT_NE(out.find("resumed from the journal"), std::string::npos) << out;
  EXPECT_NE(out.find("next cycle 13"), std::string::npos) << out;
}

TEST(Cslrun, SecondEngineOnTheSameFoldersIsRefused) {
  TempDir tmp;
  Child first(CSLRUN_PATH, {"--rpl-dir", tmp / "rpl", "--out", tmp / "out", "--period", "0.05"},
              tmp / "first.log");
  // Wait until the first holds its locks (its output files appear after that).
  for (int i = 0; i < 200 && !exists(tmp / "out/tasks.xml"); ++i) ::usleep(10000);
  std::string out;
  EXPECT_EQ(cslrun({"--rpl-dir", tmp / "rpl", "--out", tmp / "out2", "--clock", "simulated",
                    "--until", "1"},
                   out),
            1);
  EXPECT_NE(out.find("locked by another engine"), std::string::npos) << out;
  first.kill(SIGTERM);  // a clean stop: exit 0
  EXPECT_EQ(first.wait(), 0);
}

}  // namespace
}  // namespace csl::runtime
