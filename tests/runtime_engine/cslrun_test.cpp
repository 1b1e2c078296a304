// cslrun on the command line: options, exit codes (0 ok, 1 runtime error, 2 usage).
#include <gtest/gtest.h>

#include <filesystem>

#include "runtime/engine/sqlite_db.h"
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
  // Bounded at 10 s: a loaded CI machine can take seconds to start a process.
  for (int i = 0; i < 1000 && !exists(tmp / "out/tasks.xml"); ++i) ::usleep(10000);
  ASSERT_TRUE(exists(tmp / "out/tasks.xml")) << "the first engine did not start";
  std::string out;
  EXPECT_EQ(cslrun({"--rpl-dir", tmp / "rpl", "--out", tmp / "out2", "--clock", "simulated",
                    "--until", "1"},
                   out),
            1);
  EXPECT_NE(out.find("locked by another engine"), std::string::npos) << out;
  first.kill(SIGTERM);  // a clean stop: exit 0
  EXPECT_EQ(first.wait(), 0);
}

TEST(Cslrun, DeletingAnEnginesFilesDoesNotLetASecondEngineIn) {
  TempDir tmp;
  Child first(CSLRUN_PATH, {"--rpl-dir", tmp / "rpl", "--out", tmp / "out", "--period", "0.05"},
              tmp / "first.log");
  // Bounded at 10 s: a loaded CI machine can take seconds to start a process.
  for (int i = 0; i < 1000 && !exists(tmp / "out/tasks.xml"); ++i) ::usleep(10000);
  ASSERT_TRUE(exists(tmp / "out/tasks.xml")) << "the first engine did not start";
  for (const auto& e : std::filesystem::directory_iterator(tmp / "out")) {
    std::filesystem::remove(e.path());
  }
  std::string out;
  EXPECT_EQ(cslrun({"--rpl-dir", tmp / "rpl2", "--out", tmp / "out", "--clock", "simulated",
                    "--until", "1"},
                   out),
            1);
  EXPECT_NE(out.find("locked by another engine"), std::string::npos) << out;
  first.kill(SIGTERM);
  EXPECT_EQ(first.wait(), 0) << read_file(tmp / "first.log");
}

TEST(Cslrun, LinksPlantedInTheFoldersNeverChangeTheirTargets) {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "rpl");
  std::filesystem::create_directories(tmp / "out");
  write_file(tmp / "victim", "precious\n");
  for (const char* name : {"rpl/.cslrun.lock", "out/cslrun.lock", "rpl/1.xml.rejected.txt.tmp",
                           "rpl/2.xml.rejected.txt", "out/tasks.xml.tmp", "rpl/1.xml"}) {
    std::filesystem::create_symlink(tmp / "victim", tmp / name);
  }
  write_file(tmp / "rpl/2.xml", "<RPL><oops/></RPL>\n");
  std::filesystem::create_symlink("/proc/self/environ", tmp / "rpl/3.xml");
  std::string out;
  ASSERT_EQ(cslrun({"--rpl-dir", tmp / "rpl", "--out", tmp / "out", "--clock", "simulated",
                    "--until", "1", "--no-sync"},
                   out),
            0)
      << out;
  EXPECT_EQ(read_file(tmp / "victim"), "precious\n");
  EXPECT_EQ(journal_rows(tmp / "out", "SELECT number, outcome, text IS NULL FROM patches"),
            (std::vector<std::string>{"1|rejected|1", "2|rejected|0", "3|rejected|1"}));
  EXPECT_EQ(read_file(tmp / "rpl/3.xml.rejected.txt").find("PATH="), std::string::npos);
}

TEST(Cslrun, DamagedJournalValuesExitOneWithAClearMessage) {
  TempDir tmp;
  const std::vector<std::string> args = {"--rpl-dir", tmp / "rpl", "--out", tmp / "out",
                                         "--clock", "simulated", "--until", "1", "--no-sync"};
  std::filesystem::create_directories(tmp / "rpl");
  publish_rpl(tmp / "rpl", 1, rpl({add_visit("A"), add_token("A", "a1")}));
  std::string out;
  ASSERT_EQ(cslrun(args, out), 0) << out;
  std::filesystem::copy_file(tmp / "out/journal.sqlite", tmp / "pristine.sqlite");
  const std::pair<const char*, const char*> damages[] = {
      {"UPDATE meta SET value = 'abc' WHERE key = 'period'", "meta.period is 'abc'"},
      {"UPDATE meta SET value = '1e400' WHERE key = 'period'", "meta.period is '1e400'"},
      {"UPDATE meta SET value = 'nan' WHERE key = 'period'", "meta.period is 'nan'"},
      {"UPDATE patches SET file = 'abc'", "patches.file of patch 1 is 'abc'"},
      {"UPDATE patches SET file = '12345678901234567890'", "is '12345678901234567890'"},
  };
  for (const auto& [sql_text, message] : damages) {
    std::filesystem::copy_file(tmp / "pristine.sqlite", tmp / "out/journal.sqlite",
                               std::filesystem::copy_options::overwrite_existing);
    {
      std::string error;
      auto db = sql::Database::open(tmp / "out/journal.sqlite", error);
      ASSERT_TRUE(db && db->exec(sql_text)) << error;
    }
    EXPECT_EQ(cslrun(args, out), 1) << sql_text << "\n" << out;
    EXPECT_NE(out.find(message), std::string::npos) << sql_text << "\n" << out;
  }
}

TEST(Cslrun, EmptyOrForeignJournalIsRefusedNotAdopted) {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "out");
  const std::vector<std::string> args = {"--rpl-dir", tmp / "rpl", "--out", tmp / "out",
                                         "--clock", "simulated", "--until", "1", "--no-sync"};
  std::string out;
  write_file(tmp / "out/journal.sqlite", "");
  EXPECT_EQ(cslrun(args, out), 1) << out;
  EXPECT_NE(out.find("journal.sqlite: not a cslrun journal (the file is empty)"),
            std::string::npos)
      << out;
  EXPECT_EQ(read_file(tmp / "out/journal.sqlite"), "");
  std::filesystem::remove(tmp / "out/journal.sqlite");
  {
    std::string error;
    auto db = sql::Database::open(tmp / "out/journal.sqlite", error);
    ASSERT_TRUE(db && db->exec("CREATE TABLE notes(text TEXT)")) << error;
  }
  EXPECT_EQ(cslrun(args, out), 1) << out;
  EXPECT_NE(out.find("not a cslrun journal"), std::string::npos) << out;
  EXPECT_EQ(journal_rows(tmp / "out", "SELECT name FROM sqlite_master"),
            std::vector<std::string>{"notes"});
}

}  // namespace
}  // namespace csl::runtime
