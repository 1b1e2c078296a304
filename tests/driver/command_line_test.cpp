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

// Parses `value` for an option checked by `check`; the parse-error code or nullopt.
std::optional<int> parse_checked(const CLI::Validator& check, const std::string& value,
                                 std::string& err_text) {
  CLI::App app{"cslx"};
  std::string target;
  app.add_option("--x", target)->check(check);
  std::ostringstream out, err;
  const char* argv[] = {"cslx", "--x", value.c_str()};
  std::optional<int> code = parse_command_line(app, 3, argv, out, err);
  err_text = err.str();
  return code;
}

TEST(NumberIn, RefusesNaNInfinitiesAndNumbersOutsideTheBoundsAndSaysTheBounds) {
  std::string err;
  for (const char* bad : {"nan", "inf", "-inf", "1e-300", "3601", "x", ""}) {
    EXPECT_EQ(parse_checked(number_in(0.001, 3600), bad, err), std::optional<int>(kExitUsage))
        << bad;
  }
  EXPECT_NE(err.find("from 0.001 to 3600"), std::string::npos) << err;
  for (const char* good : {"0.001", "0.25", "3600"}) {
    EXPECT_EQ(parse_checked(number_in(0.001, 3600), good, err), std::nullopt) << good << err;
  }
}

TEST(WholeNumberIn, RefusesSignsFractionsAndOverflow) {
  std::string err;
  for (const char* bad : {"-5", "+5", "1.5", "99999999999999999999999", "1e3", ""}) {
    EXPECT_EQ(parse_checked(whole_number_in(0, 1000), bad, err), std::optional<int>(kExitUsage))
        << bad;
  }
  EXPECT_EQ(parse_checked(whole_number_in(0, 1000), "1001", err), std::optional<int>(kExitUsage));
  EXPECT_EQ(parse_checked(whole_number_in(0, 1000), "1000", err), std::nullopt) << err;
}

}  // namespace
}  // namespace csl::driver
