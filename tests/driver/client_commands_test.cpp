// cslc submit, state, watch and history (docs/CLIENT.md) in-process, where they need no
// server: usage errors, an unreachable server, a token file that cannot be used. Against
// real servers: tests/client/client_blackbox.sh.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "driver/cslc/cslc.h"
#include "tests/common/temp_dir.h"

namespace csl {
namespace {
using ::testing::HasSubstr;
namespace fs = std::filesystem;

struct Outcome {
  int code = 0;
  std::string out;
  std::string err;
};

Outcome cslc(std::vector<std::string> args) {
  args.insert(args.begin(), "cslc");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  Outcome run;
  run.code = driver::run_cslc(static_cast<int>(argv.size()), argv.data(), out, err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

// No CSL_SERVER or CSL_TOKEN from the environment the tests run in.
struct ClientCommands : ::testing::Test {
  void SetUp() override {
    ::unsetenv("CSL_SERVER");
    ::unsetenv("CSL_TOKEN");
  }
};

TEST_F(ClientCommands, AreListedInCslcsHelp) {
  const Outcome help = cslc({"--help"});
  EXPECT_EQ(help.code, 0);
  for (const char* command : {"submit", "state", "watch", "history"}) EXPECT_THAT(help.out, HasSubstr(command));
}

TEST_F(ClientCommands, WithoutAServerAreAUsageErrorNamingCslServer) {
  for (const char* command : {"state", "watch", "history"}) {
    const Outcome run = cslc({command});
    EXPECT_EQ(run.code, 2) << command;
    EXPECT_THAT(run.err, HasSubstr("give --server http://HOST:PORT or set CSL_SERVER"));
  }
}

TEST_F(ClientCommands, RefuseAServerUrlWithAPathAsUsage) {
  const Outcome run = cslc({"state", "--server", "http://127.0.0.1:8080/api/v1/state"});
  EXPECT_EQ(run.code, 2);
  EXPECT_THAT(run.err, HasSubstr("is not a server URL"));
}

TEST_F(ClientCommands, ToAnUnreachableServerAreOneErrorNamingTheUrlAndExitOne) {
  for (std::vector<std::string> args : {std::vector<std::string>{"state"}, {"history"}, {"watch"}}) {
    args.insert(args.end(), {"--server", "http://127.0.0.1:1", "--connect-timeout", "2"});
    const Outcome run = cslc(args);
    EXPECT_EQ(run.code, 1) << args[0];
    EXPECT_THAT(run.err, HasSubstr("error: cannot reach the server at http://127.0.0.1:1: ")) << args[0];
  }
}

TEST_F(ClientCommands, GiveTokenAndTokenFileTogetherAsUsage) {
  const Outcome run = cslc({"state", "--server", "http://127.0.0.1:1", "--token", "a", "--token-file", "f"});
  EXPECT_EQ(run.code, 2);
}

TEST_F(ClientCommands, ReadNoTokenThroughASymbolicLink) {
  const test::TempDir dir("csl-client-commands");
  fs::create_symlink(dir.write("token", "abc\n"), dir / "link");
  const Outcome run = cslc({"state", "--server", "http://127.0.0.1:1", "--token-file", dir / "link"});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.err, HasSubstr("symbolic link"));
}

TEST_F(ClientCommands, SubmitOfAMissingFileIsTheReadersErrorAndSendsNothing) {
  const Outcome run = cslc({"submit", "/nonexistent/patch.csl", "--server", "http://127.0.0.1:1"});
  EXPECT_EQ(run.code, 1);
  EXPECT_THAT(run.err, HasSubstr("/nonexistent/patch.csl"));
  EXPECT_THAT(run.err, ::testing::Not(HasSubstr("cannot reach")));
}

}  // namespace
}  // namespace csl
