// The golden file tests: every case under tests/golden/COMMAND/ runs the cslc binary as
// `cslc COMMAND FILE [the words of FILE.args]` from the source directory, and its exit
// code, stdout and stderr must equal FILE.expected. A case's name says whether it must
// succeed: `ok_` cases exit 0, `fail_` cases exit non-zero; any other name is an error.
// Files named *.patch.* are inputs of other cases, not cases. CSL_UPDATE_GOLDEN=1
// rewrites the expectations (scripts/update-golden.sh); the exit-code rule still holds.
// An .expected or .args file without its case is an error too.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/temp_dir.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

// The folders, each named after the cslc subcommand its cases run.
constexpr const char* kCommands[] = {"check", "to-xml", "to-text", "analyze", "to-promela"};

struct GoldenCase {
  std::string command;  // the folder name
  std::string input;    // relative to the source dir, as diagnostics will print it
  std::string name;     // the file name
};

// gtest prints a failing case by its input path.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.input; }

bool is_case_input(const fs::path& path) {
  const std::string ext = path.extension().string();
  return (ext == ".xml" || ext == ".csl") && path.filename().string().find(".patch.") == std::string::npos;
}

std::vector<GoldenCase> collect_cases() {
  std::vector<GoldenCase> cases;
  const fs::path root = fs::path(CSL_SOURCE_DIR) / "tests" / "golden";
  for (const char* command : kCommands) {
    for (const auto& entry : fs::directory_iterator(root / command)) {
      if (!is_case_input(entry.path())) continue;
      const std::string name = entry.path().filename().string();
      cases.push_back({command, "tests/golden/" + std::string(command) + "/" + name, name});
    }
  }
  std::sort(cases.begin(), cases.end(),
            [](const GoldenCase& a, const GoldenCase& b) { return a.input < b.input; });
  return cases;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Extra arguments for a case, from FILE.args beside it (words separated by blanks).
std::vector<std::string> extra_arguments(const GoldenCase& c) {
  std::vector<std::string> words;
  std::ifstream in(c.input + ".args");
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

struct Outcome {
  int exit_code = -1;  // 128 + signal when killed
  std::string out;
  std::string err;
};

// Runs the cslc binary with stdin from /dev/null and stdout, stderr into files of a
// temporary folder of its own (removed on return).
Outcome run_cslc(const std::vector<std::string>& args) {
  const csl::test::TempDir dir("csl-golden");
  const std::string out_path = dir / "stdout";
  const std::string err_path = dir / "stderr";
  std::vector<std::string> words = {CSLC_PATH};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  Outcome outcome;
  const int spawned = posix_spawn(&pid, CSLC_PATH, &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) {
    outcome.err = "cannot start " + std::string(CSLC_PATH) + "\n";
    return outcome;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  outcome.out = read_file(out_path);
  outcome.err = read_file(err_path);
  return outcome;
}

std::string render(const Outcome& o) {
  return "exit: " + std::to_string(o.exit_code) + "\n--- stdout\n" + o.out + "--- stderr\n" + o.err;
}

class Golden : public testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesExpectation) {
  ASSERT_EQ(chdir(CSL_SOURCE_DIR), 0);
  const GoldenCase& c = GetParam();
  const bool must_fail = c.name.starts_with("fail_");
  ASSERT_TRUE(must_fail || c.name.starts_with("ok_"))
      << c.input << ": a case's name starts with ok_ (exits 0) or fail_ (exits non-zero)";

  std::vector<std::string> args = {c.command, c.input};
  for (std::string& word : extra_arguments(c)) args.push_back(std::move(word));
  const Outcome outcome = run_cslc(args);
  ASSERT_LT(outcome.exit_code, 128) << c.input << ": cslc crashed\n" << outcome.err;
  if (must_fail) {
    EXPECT_NE(outcome.exit_code, 0) << c.input << " is a fail_ case but cslc succeeded";
  } else {
    EXPECT_EQ(outcome.exit_code, 0) << c.input << " is an ok_ case but cslc failed:\n" << outcome.err;
  }

  const std::string actual = render(outcome);
  const fs::path expected_path = c.input + ".expected";
  if (std::getenv("CSL_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(expected_path, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(fs::exists(expected_path))
      << "no " << expected_path << "; run scripts/update-golden.sh and review it";
  EXPECT_EQ(read_file(expected_path), actual) << "case " << c.input;
}

// Every folder holds cases, and there are cases of both kinds: a folder emptied or
// renamed by mistake would otherwise only mean fewer instances of the test above.
TEST(GoldenFolders, EachHoldsCases) {
  const std::vector<GoldenCase> cases = collect_cases();
  for (const char* command : kCommands) {
    const auto count = std::count_if(cases.begin(), cases.end(),
                                     [&](const GoldenCase& c) { return c.command == command; });
    EXPECT_GT(count, 0) << "tests/golden/" << command << " has no case";
  }
  const auto failing = std::count_if(cases.begin(), cases.end(),
                                     [](const GoldenCase& c) { return c.name.starts_with("fail_"); });
  EXPECT_GT(failing, 0);
  EXPECT_LT(failing, static_cast<std::ptrdiff_t>(cases.size()));
}

// An expectation or an argument file without its case is left over from a renamed or
// deleted case: it would never be checked.
TEST(GoldenFolders, EveryExpectationAndArgumentFileHasItsCase) {
  const fs::path root = fs::path(CSL_SOURCE_DIR) / "tests" / "golden";
  for (const char* command : kCommands) {
    for (const auto& entry : fs::directory_iterator(root / command)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".expected" && ext != ".args") continue;
      const fs::path input = fs::path(entry.path()).replace_extension();
      EXPECT_TRUE(fs::exists(input) && is_case_input(input)) << entry.path() << " belongs to no case";
    }
  }
}

std::string case_name(const testing::TestParamInfo<GoldenCase>& info) {
  std::string name = info.param.input.substr(std::string("tests/golden/").size());
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, testing::ValuesIn(collect_cases()), case_name);

}  // namespace
