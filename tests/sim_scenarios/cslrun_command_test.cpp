// `cslrun --sim` as a user types it, through the cslrun binary: the shortest forms, the
// defaults they imply, and what a closed stdout or a bad --patch does.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/runtime_engine/child_process.h"
#include "tests/sim_scenarios/scenario_fixture.h"

extern char** environ;

namespace csl::sim_runner::testing {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

// cslrun with `args`, in the folder `cwd`; `output` gets stdout + stderr.
int cslrun_in(const fs::path& cwd, const std::vector<std::string>& args, std::string& output) {
  std::string command = "cd '" + cwd.string() + "' && exec '" CSLRUN_PATH "'";
  for (const std::string& a : args) command += " '" + a + "'";
  return runtime::testing::run_program("/bin/sh", {"-c", command}, output);
}

const std::string kFig5 = example("fig5-constrained-concurrency.xml");
const std::string kFig5Text = example("fig5-constrained-concurrency.csl");
const std::string kTwoUavs = example("fleets/two-uavs.xml");

TEST(CslrunCommand, WithoutRplDirTheFolderIsOutRplAndFig5RunsToTheEnd) {
  const test::TempDir tmp("csl-cslrun-rpl-default");
  const fs::path& dir = tmp.path();
  std::string output;
  ASSERT_EQ(cslrun_in(dir, {"--sim", "--fleet", kTwoUavs, "--initial", kFig5, "--out", "run",
                            "--until", "done", "--no-sync", "-q"},
                      output),
            0)
      << output;
  EXPECT_NE(output.find("the RPL folder is run/rpl"), std::string::npos) << output;
  EXPECT_TRUE(fs::is_directory(dir / "run/rpl"));
  // Figure 5: tasks 1 and 2 on the border, then one task each in missions 2 and 3.
  EXPECT_EQ(count_of(read(dir / "run/tasks.xml"), "status=\"done\""), 4) << read(dir / "run/tasks.xml");
}

TEST(CslrunCommand, MissionAsTheOneArgumentRunsWithADefaultFleetIntoANewFolderUnderRuns) {
  const test::TempDir tmp("csl-cslrun-mission-only");
  const fs::path& dir = tmp.path();
  std::string output;
  ASSERT_EQ(cslrun_in(dir, {"--sim", kFig5Text, "--until", "done"}, output), 0) << output;
  const fs::path run = dir / "runs/fig5-constrained-concurrency";
  EXPECT_NE(output.find("the outputs are in runs/fig5-constrained-concurrency\n"),
            std::string::npos)
      << output;
  EXPECT_EQ(count_of(read(run / "tasks.xml"), "status=\"done\""), 4) << output;
  EXPECT_TRUE(fs::exists(run / "tracks.kml"));
  const std::string summary = read(run / "summary.txt");
  EXPECT_NE(summary.find("uav1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("uav2"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("uav3"), std::string::npos) << summary;

  // The next run gets a folder of its own, and --vehicles sizes the default fleet.
  ASSERT_EQ(cslrun_in(dir, {"--sim", kFig5Text, "--until", "done", "--vehicles", "3", "-q", "--no-sync"},
                      output),
            0)
      << output;
  EXPECT_NE(output.find("the outputs are in runs/fig5-constrained-concurrency-2\n"),
            std::string::npos)
      << output;
  EXPECT_NE(read(dir / "runs/fig5-constrained-concurrency-2/summary.txt").find("uav3"),
            std::string::npos);
}

TEST(CslrunCommand, DefaultFleetNeedsAMissionWithAPosition) {
  const test::TempDir tmp("csl-cslrun-no-mission");
  const fs::path& dir = tmp.path();
  std::string output;
  EXPECT_EQ(cslrun_in(dir, {"--sim", "--out", "run", "--until", "done"}, output), 1);
  EXPECT_NE(output.find("--sim without --fleet places a default fleet near the mission"),
            std::string::npos)
      << output;
  EXPECT_EQ(cslrun_in(dir, {"--sim", "--fleet", kTwoUavs, "--vehicles", "3", "--out", "run",
                            "--until", "done"},
                      output),
            2);
}

TEST(CslrunCommand, UnreadablePatchFileIsAnErrorAtStartAndNothingIsSubmitted) {
  const test::TempDir tmp("csl-cslrun-bad-patch");
  const fs::path& dir = tmp.path();
  fs::create_directories(dir / "a-folder");
  std::string output;
  EXPECT_EQ(cslrun_in(dir, {"--sim", "--fleet", kTwoUavs, "--initial", kFig5, "--out", "run",
                            "--until", "done", "--patch", "5:a-folder"},
                      output),
            1);
  EXPECT_NE(output.find("--patch 5:a-folder: 'a-folder' is not a regular file"), std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(dir / "run/rpl/1.xml"));
  EXPECT_EQ(cslrun_in(dir, {"--sim", "--fleet", kTwoUavs, "--initial", kFig5, "--out", "run",
                            "--until", "done", "--patch", "1e19:" + kFig5},
                      output),
            1);
  EXPECT_NE(output.find("the time must be at most 1e+09 s"), std::string::npos) << output;
}

// cslrun with stdout and stderr the write end of a pipe whose read end is closed: every
// write fails (EPIPE). The exit code, or 128 + the signal that ended it.
int cslrun_into_closed_pipe(const std::vector<std::string>& args) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  ::close(fds[0]);
  std::vector<std::string> all = {CSLRUN_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;  // SIGPIPE as a shell leaves it, whatever this process does with it
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, CSLRUN_PATH, &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fds[1]);
  if (spawned != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

TEST(CslrunCommand, ClosedStdoutEndsTheOutputNotTheRun) {
  const test::TempDir tmp("csl-cslrun-closed-stdout");
  const fs::path& dir = tmp.path();
  EXPECT_EQ(cslrun_into_closed_pipe({"--sim", "--fleet", kTwoUavs, "--initial", kFig5, "--out",
                                     (dir / "run").string(), "--until", "done", "--no-sync"}),
            0);
  EXPECT_EQ(count_of(read(dir / "run/tasks.xml"), "status=\"done\""), 4);
  EXPECT_TRUE(fs::exists(dir / "run/summary.txt"));
}

}  // namespace
}  // namespace csl::sim_runner::testing
