// Runs every golden case in-process through the cslc driver and compares the result
// with the case's .expected file. CSL_UPDATE_GOLDEN=1 rewrites the expectations.
// FILE.args holds extra arguments; files named *.patch.* are inputs of other cases.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "driver/cslc/cslc.h"

namespace {

namespace fs = std::filesystem;

struct GoldenCase {
  std::string command;  // the folder name: check, to-xml, to-text
  std::string input;    // relative to the source dir, as diagnostics will print it
};

std::vector<GoldenCase> collect_cases() {
  std::vector<GoldenCase> cases;
  fs::path root = fs::path(CSL_SOURCE_DIR) / "tests" / "golden";
  for (const char* command : {"check", "to-xml", "to-text", "analyze", "to-promela"}) {
    if (!fs::exists(root / command)) continue;
    for (const auto& entry : fs::directory_iterator(root / command)) {
      std::string ext = entry.path().extension().string();
      if (ext != ".xml" && ext != ".csl") continue;
      if (entry.path().filename().string().find(".patch.") != std::string::npos) continue;
      cases.push_back({command, "tests/golden/" + std::string(command) + "/" +
                                    entry.path().filename().string()});
    }
  }
  std::sort(cases.begin(), cases.end(),
            [](const GoldenCase& a, const GoldenCase& b) { return a.input < b.input; });
  return cases;
}

// Extra arguments for a case, from FILE.args beside it (words separated by blanks).
std::vector<std::string> extra_arguments(const GoldenCase& c) {
  std::vector<std::string> words;
  std::ifstream in(c.input + ".args");
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::string run(const GoldenCase& c) {
  std::vector<std::string> extra = extra_arguments(c);
  std::vector<const char*> argv = {"cslc", c.command.c_str(), c.input.c_str()};
  for (const std::string& word : extra) argv.push_back(word.c_str());
  std::ostringstream out, err;
  int code = csl::driver::run_cslc(static_cast<int>(argv.size()), argv.data(), out, err);
  return "exit: " + std::to_string(code) + "\n--- stdout\n" + out.str() + "--- stderr\n" + err.str();
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

class Golden : public testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesExpectation) {
  ASSERT_EQ(chdir(CSL_SOURCE_DIR), 0);
  const GoldenCase& c = GetParam();
  std::string actual = run(c);
  fs::path expected_path = c.input + ".expected";
  if (std::getenv("CSL_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(expected_path, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(fs::exists(expected_path))
      << "no " << expected_path << "; run scripts/update-golden.sh and review it";
  EXPECT_EQ(read_file(expected_path), actual) << "case " << c.input;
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
