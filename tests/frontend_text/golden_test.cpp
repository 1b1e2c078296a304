// Golden files. data/valid/NAME.csl must parse; NAME.dump is its AST dump (with
// locations) and NAME.print its canonical text. data/errors/NAME.csl must fail with
// exactly the diagnostics listed in its `// expect: LINE:COL: message` comments, in
// report order. CSL_UPDATE_GOLDEN=1 rewrites the .dump and .print files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "frontend/text/text_printer.h"
#include "text_test_support.h"

namespace csl::frontend::testing {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(data_path(folder))) {
    if (entry.path().extension() == ".csl") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void check_or_update(const fs::path& expected_file, const std::string& actual) {
  if (std::getenv("CSL_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(expected_file, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(fs::exists(expected_file)) << expected_file << " is missing (run with CSL_UPDATE_GOLDEN=1)";
  EXPECT_EQ(slurp(expected_file.string()), actual) << "differs from " << expected_file;
}

TEST(Golden, ValidFilesParseDumpAndPrint) {
  auto files = inputs("valid");
  ASSERT_GE(files.size(), 8u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    Parsed parsed = parse(slurp(file.string()));
    ASSERT_TRUE(parsed.document.has_value()) << parsed.errors;
    EXPECT_EQ(parsed.errors, "");
    fs::path stem = file;
    stem.replace_extension();
    check_or_update(stem.string() + ".dump", ast::dump(*parsed.document, true));
    check_or_update(stem.string() + ".print", write_text(*parsed.document));
  }
}

std::string expectations(const std::string& text) {
  std::string out;
  const std::string marker = "// expect: ";
  for (std::size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1)) {
    std::size_t begin = at + marker.size();
    std::size_t end = text.find('\n', begin);
    out += text.substr(begin, end - begin) + "\n";
  }
  return out;
}

TEST(Golden, ErrorFilesReportExactlyTheExpectedDiagnostics) {
  auto files = inputs("errors");
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    std::string text = slurp(file.string());
    std::string expected = expectations(text);
    ASSERT_FALSE(expected.empty()) << "no '// expect:' line";
    Parsed parsed = parse(text);
    EXPECT_FALSE(parsed.document.has_value());
    EXPECT_EQ(parsed.errors, expected);
  }
}

}  // namespace
}  // namespace csl::frontend::testing
