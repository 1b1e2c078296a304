// What every command line shares (driver/command_line.h).
#include "driver/command_line.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <sstream>
#include <stdexcept>

namespace csl::driver {
namespace {

TEST(RunMain, AnExceptionThatEscapesTheRunIsOneLineAndExitOne) {
  std::ostringstream err;
  EXPECT_EQ(run_main("cslx", err, []() -> int { throw std::runtime_error("boom"); }), kExitErrors);
  EXPECT_EQ(err.str(), "cslx: internal error: boom\n");
  EXPECT_EQ(run_main("cslx", err, []() -> int { throw 42; }), kExitErrors);
}

TEST(RunMain, ReturnsTheExitCodeOfTheRun) {
  std::ostringstream err;
  EXPECT_EQ(run_main("cslx", err, [] { return kExitUsage; }), kExitUsage);
  EXPECT_EQ(err.str(), "");
}

TEST(ParseCommandLine, HelpGoesToOutAndExitsZeroAParseErrorToErrAndExitsTwo) {
  CLI::App app{"cslx: a test"};
  int n = 0;
  app.add_option("--n", n, "A number")->check(CLI::Range(1, 9));
  std::ostringstream out, err;
  const char* help[] = {"cslx", "--help"};
  EXPECT_EQ(parse_command_line(app, 2, help, out, err), std::optional<int>(kExitOk));
  EXPECT_NE(out.str().find("--n"), std::string::npos);
  EXPECT_EQ(err.str(), "");
  const char* bad[] = {"cslx", "--n", "99"};
  out.str("");
  EXPECT_EQ(parse_command_line(app, 3, bad, out, err), std::optional<int>(kExitUsage));
  EXPECT_NE(err.str().find("--n"), std::string::npos) << err.str();
  EXPECT_EQ(out.str(), "");
  const char* good[] = {"cslx", "--n", "3"};
  EXPECT_EQ(parse_command_line(app, 3, good, out, err), std::nullopt);
  EXPECT_EQ(n, 3);
}

}  // namespace
}  // namespace csl::driver
