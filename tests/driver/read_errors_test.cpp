// A file that cannot be read, and output that cannot be written, give a clear error and
// exit 1 in every command that reads or writes one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "driver/cslc/cslc.h"
#include "driver/cslrun/sim_plugin.h"
#include "driver/cslrun/cslrun.h"
#include "driver/cslrun/test_ccs_plugin.h"
#include "tests/common/temp_dir.h"

namespace csl {
namespace {
using ::testing::HasSubstr;
namespace fs = std::filesystem;

// A regular file (size 0) whose read fails with EIO.
constexpr const char* kUnreadable = "/proc/self/mem";

std::string example(const std::string& name) { return (fs::path(CSL_SOURCE_DIR) / "examples" / name).string(); }

struct Outcome {
  int code = 0;
  std::string out;
  std::string err;
};

Outcome cslc(std::vector<std::string> args, std::ostream* out_stream = nullptr) {
  args.insert(args.begin(), "cslc");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  Outcome run;
  run.code = driver::run_cslc(static_cast<int>(argv.size()), argv.data(), out_stream ? *out_stream : out, err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

Outcome cslrun(std::vector<std::string> args) {
  const test::TempDir dir("csl-driver-test");
  std::vector<std::string> all = {"cslrun", "--rpl-dir", dir / "rpl", "--out", dir / "out",
                                  "--no-sync", "-q", "--clock", "simulated", "--until", "1"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<const char*> argv;
  for (const std::string& a : all) argv.push_back(a.c_str());
  std::vector<std::unique_ptr<driver::CcsPlugin>> plugins;
  plugins.push_back(driver::make_test_ccs_plugin());
  plugins.push_back(driver::make_sim_plugin());
  std::ostringstream out, err;
  Outcome run;
  run.code = driver::run_cslrun(static_cast<int>(argv.size()), argv.data(), out, err, std::move(plugins));
  run.out = out.str();
  run.err = err.str();
  return run;
}

// A stream buffer that refuses every byte, as a full disk does.
class FullDisk : public std::streambuf {
 protected:
  int_type overflow(int_type) override { return traits_type::eof(); }
  std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
};

TEST(ReadErrors, CslcCheckOfAnUnreadableFileIsAClearErrorAndExit1) {
  Outcome run = cslc({"check", kUnreadable});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.err, HasSubstr("cannot read '/proc/self/mem': Input/output error"));
}

TEST(ReadErrors, CslcAnalyzeOfAnUnreadablePatchIsAClearErrorAndExit1) {
  Outcome run = cslc({"analyze", example("fig3-sequencing.xml"), "--patch", kUnreadable});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.err, HasSubstr("cannot read '/proc/self/mem'"));
}

TEST(ReadErrors, CslrunWithAnUnreadableInitialControllerIsAClearErrorAndExit1) {
  Outcome run = cslrun({"--initial", kUnreadable});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.err, HasSubstr("cannot read '/proc/self/mem'"));
}

TEST(ReadErrors, CslrunWithAnUnreadableTestCcsScriptIsAClearErrorAndExit1) {
  Outcome run = cslrun({"--test-ccs", kUnreadable});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.err, HasSubstr("cannot read '/proc/self/mem'"));
}

TEST(ReadErrors, CslrunWithAnUnreadableFleetIsAClearErrorAndExit1) {
  Outcome run = cslrun({"--sim", "--fleet", kUnreadable});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.err, HasSubstr("cannot read '/proc/self/mem'"));
}

TEST(WriteErrors, EveryOutputWritingSubcommandFailsOnAFullDisk) {
  for (const char* command : {"to-xml", "to-text", "dot", "to-promela", "check"}) {
    FullDisk full;
    std::ostream out(&full);
    Outcome run = cslc({command, example("fig3-sequencing.xml")}, &out);
    EXPECT_EQ(run.code, 1) << command;
    EXPECT_THAT(run.err, HasSubstr("cannot write the output")) << command;
  }
}

}  // namespace
}  // namespace csl
