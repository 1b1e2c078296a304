// Every numeric option of cslc, cslrun and cslexp refuses a NaN or an infinity with a
// usage error (exit 2), whatever check it has of its own (driver/command_line.h): one
// test per class of option, then one option of each tool end to end.
#include "driver/command_line.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "driver/cslc/cslc.h"
#include "driver/cslexp/cslexp.h"
#include "driver/cslrun/cslrun.h"
#include "driver/cslrun/sim_plugin.h"
#include "tests/common/temp_dir.h"

namespace csl {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::vector<std::string> kNonFinite = {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e400"};

// Parses `--x VALUE` for an app whose option --x is added by `add` (into a subcommand
// "sub" when `in_subcommand`); the parse-error code or nullopt.
template <class Add>
std::optional<int> parse_one(Add add, const std::string& value, bool in_subcommand = false) {
  CLI::App app{"cslx"};
  CLI::App* target = in_subcommand ? app.add_subcommand("sub", "a subcommand") : &app;
  add(*target);
  std::vector<const char*> argv = {"cslx"};
  if (in_subcommand) argv.push_back("sub");
  argv.push_back("--x");
  argv.push_back(value.c_str());
  std::ostringstream out, err;
  return driver::parse_command_line(app, static_cast<int>(argv.size()), argv.data(), out, err);
}

TEST(NumericOptions, AFloatOptionCheckedByPositiveNumberRefusesNaNAndInfinity) {
  double x = 0;
  auto add = [&](CLI::App& app) { app.add_option("--x", x)->check(CLI::PositiveNumber); };
  for (const std::string& bad : kNonFinite) {
    EXPECT_EQ(parse_one(add, bad), std::optional<int>(driver::kExitUsage)) << bad;
  }
  EXPECT_EQ(parse_one(add, "0.25"), std::nullopt);
  EXPECT_EQ(x, 0.25);
}

TEST(NumericOptions, AFloatOptionWithoutACheckRefusesNaNAndInfinity) {
  double x = 0;
  auto add = [&](CLI::App& app) { app.add_option("--x", x); };
  for (const std::string& bad : kNonFinite) {
    EXPECT_EQ(parse_one(add, bad), std::optional<int>(driver::kExitUsage)) << bad;
  }
  EXPECT_EQ(parse_one(add, "-3.5"), std::nullopt);
}

TEST(NumericOptions, IntegerOptionsRefuseNaNAndInfinity) {
  int i = 0;
  std::size_t u = 0;
  auto add_int = [&](CLI::App& app) { app.add_option("--x", i)->check(CLI::Range(1, 100)); };
  auto add_unsigned = [&](CLI::App& app) { app.add_option("--x", u)->check(CLI::PositiveNumber); };
  for (const std::string& bad : kNonFinite) {
    EXPECT_EQ(parse_one(add_int, bad), std::optional<int>(driver::kExitUsage)) << bad;
    EXPECT_EQ(parse_one(add_unsigned, bad), std::optional<int>(driver::kExitUsage)) << bad;
  }
  EXPECT_EQ(parse_one(add_int, "7"), std::nullopt);
}

TEST(NumericOptions, OptionsOfSubcommandsAndOptionGroupsRefuseNaNAndInfinity) {
  double x = 0;
  auto in_group = [&](CLI::App& app) {
    app.add_option_group("Group", "an option group")->add_option("--x", x);
  };
  EXPECT_EQ(parse_one(in_group, "nan"), std::optional<int>(driver::kExitUsage));
  EXPECT_EQ(parse_one([&](CLI::App& app) { app.add_option("--x", x); }, "inf", /*in_subcommand=*/true),
            std::optional<int>(driver::kExitUsage));
}

TEST(NumericOptions, TextOptionsMayBeNaN) {
  std::string name;
  EXPECT_EQ(parse_one([&](CLI::App& app) { app.add_option("--x", name); }, "nan"), std::nullopt);
  EXPECT_EQ(name, "nan");
}

struct Outcome {
  int code = 0;
  std::string err;
};

template <class Run>
Outcome run_tool(const char* program, std::vector<std::string> args, Run run) {
  args.insert(args.begin(), program);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  Outcome o;
  o.code = run(static_cast<int>(argv.size()), argv.data(), out, err);
  o.err = err.str();
  return o;
}

std::string example(const std::string& name) {
  return (fs::path(CSL_SOURCE_DIR) / "examples" / name).string();
}

TEST(NumericOptions, CslcAnalyzePeriodAndBudgetRefuseNaNAsAUsageError) {
  for (const char* option : {"--period", "--budget"}) {
    Outcome o = run_tool("cslc", {"analyze", example("fig5-constrained-concurrency.xml"), option, "nan"},
                         [](int argc, const char* const* argv, std::ostream& out,
                            std::ostream& err) { return driver::run_cslc(argc, argv, out, err); });
    EXPECT_EQ(o.code, driver::kExitUsage) << option << o.err;
    EXPECT_THAT(o.err, HasSubstr(option)) << o.err;
  }
}

TEST(NumericOptions, CslrunAndItsSimulatorOptionsRefuseNaNAndInfinityAsAUsageError) {
  const test::TempDir dir("csl-numeric-options");
  for (auto [option, value] : std::vector<std::pair<std::string, std::string>>{
           {"--period", "nan"}, {"--speed", "inf"}, {"--loss", "nan"}, {"--turn-radius", "inf"},
           {"--resource-period", "nan"}, {"--serve-events", "inf"}}) {
    auto run = [](int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
      std::vector<std::unique_ptr<driver::CcsPlugin>> plugins;
      plugins.push_back(driver::make_sim_plugin());
      return driver::run_cslrun(argc, argv, out, err, std::move(plugins));
    };
    Outcome o = run_tool("cslrun",
                         {"--rpl-dir", dir / "rpl", "--out", dir / "out", "--no-sync",
                          "-q", "--clock", "simulated", "--until", "1", option, value},
                         run);
    EXPECT_EQ(o.code, driver::kExitUsage) << option << " " << value << ": " << o.err;
    EXPECT_THAT(o.err, HasSubstr(option)) << o.err;
  }
}

// cslrun (no CCS plugin) refuses each (option, value) as a usage error naming the option.
void expect_cslrun_refuses(const std::string& name,
                           const std::vector<std::pair<std::string, std::string>>& cases) {
  const test::TempDir dir(name);
  for (const auto& [option, value] : cases) {
    auto run = [](int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
      return driver::run_cslrun(argc, argv, out, err, {});
    };
    Outcome o = run_tool("cslrun",
                         {"--rpl-dir", dir / "rpl", "--out", dir / "out", "--no-sync",
                          "-q", "--clock", "simulated", "--until", "1", option, value},
                         run);
    EXPECT_EQ(o.code, driver::kExitUsage) << option << " " << value << ": " << o.err;
    EXPECT_THAT(o.err, HasSubstr(option)) << o.err;
  }
}

TEST(ServeOptions, TheEventRingAndTheTrackLengthAreOptionsRefusedOutsideTheirRanges) {
  expect_cslrun_refuses("csl-serve-options",
                        {{"--serve-events", "15"}, {"--serve-events", "1000001"}, {"--serve-events", "-5"},
                         {"--serve-track-points", "0"}, {"--serve-track-points", "100001"},
                         {"--serve-track-points", "2.5"}});
}

TEST(EngineLimits, ThePatchAndRejectionSizesAndTheSignalCountAreOptionsRefusedOutsideTheirRanges) {
  expect_cslrun_refuses("csl-engine-limits",
                        {{"--max-patch-bytes", "1023"}, {"--max-patch-bytes", "268435457"},
                         {"--max-rejection-bytes", "10"}, {"--max-signals", "0"}, {"--max-signals", "-1"}});
}

TEST(EngineLimits, APatchLargerThanMaxPatchBytesIsRejectedUnread) {
  const test::TempDir dir("csl-engine-patch-limit");
  fs::create_directories(dir / "rpl");
  dir.write("rpl/1.xml", "<RPL>" + std::string(2000, ' ') + "</RPL>\n");
  auto run = [](int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    return driver::run_cslrun(argc, argv, out, err, {});
  };
  Outcome o = run_tool("cslrun",
                       {"--rpl-dir", dir / "rpl", "--out", dir / "out", "--no-sync",
                        "-q", "--clock", "simulated", "--until", "1", "--max-patch-bytes", "1024"},
                       run);
  EXPECT_EQ(o.code, 0) << o.err;
  std::ifstream rejection(dir / "rpl/1.xml.rejected.txt");
  ASSERT_TRUE(rejection) << "no rejection file";
  const std::string text((std::istreambuf_iterator<char>(rejection)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("1024")) << text;
}

TEST(NumericOptions, CslexpLossAndExampleBatchRefuseNaNAsAUsageError) {
  for (const char* option : {"--loss", "--example-batch"}) {
    Outcome o = run_tool("cslexp", {"table2", "--out", "/nonexistent/never-written", option, "nan"},
                         driver::run_cslexp);
    EXPECT_EQ(o.code, driver::kExitUsage) << option << o.err;
  }
}

}  // namespace
}  // namespace csl
