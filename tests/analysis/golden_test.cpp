// Golden tests: every golden/NAME.xml is an MCL controller; its expected analysis is in
// golden/NAME.expected. With golden/NAME.rpl.xml beside it, the expectation is the
// pre-patch report of that patch instead. CSL_UPDATE_GOLDEN=1 rewrites the expectations
// (read the diff before committing it).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analyze.h"
#include "analysis/prepatch.h"
#include "analysis/prepatch_render.h"
#include "frontend/load.h"
#include "runtime/core/state.h"

namespace csl::analysis {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(CSL_SOURCE_DIR) / "tests" / "analysis" / "golden";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string severity(Severity s) {
  return s == Severity::Note ? "note" : s == Severity::Warning ? "warning" : "error";
}

std::string render(const AnalysisResult& result) {
  std::string out;
  for (const Finding& f : result.findings) {
    out += fmt::format("{}:{}: {}[{}]{} {}\n", f.location.line, f.location.column, severity(f.severity), f.code,
                       f.approximate ? " (approximate)" : "", f.message);
    for (const DiagnosticNote& n : f.notes) out += fmt::format("  note: {}\n", n.message);
  }
  out += fmt::format("components: {} ({} exact, {} bounded, {} structural)\n", result.components, result.exact,
                     result.bounded, result.structural);
  return out;
}

std::string run_case(const std::string& name) {
  SourceManager sources;
  Diagnostics diagnostics;
  auto document = frontend::load(sources, (kDir / (name + ".xml")).string(), diagnostics);
  if (!document || !document->is_mcl()) return "error: cannot load\n";
  auto state = runtime::CslState::load(std::get<ast::MclDocument>(document->body), 0, diagnostics);
  if (!state) return "error: " + (diagnostics.all().empty() ? std::string() : diagnostics.all().front().message) + "\n";
  const fs::path patch = kDir / (name + ".rpl.xml");
  if (!fs::exists(patch)) return render(analyze(*state, AnalysisOptions{}));
  auto rpl = frontend::load(sources, patch.string(), diagnostics);
  if (!rpl || rpl->is_mcl()) return "error: cannot load the patch\n";
  PrePatchReport report = check_patch(*state, std::get<ast::RplProgram>(rpl->body), PrePatchOptions{});
  // The runtime's own error wording is not this test's business: only that it rejects.
  if (!report.applies) return fmt::format("does not apply: {} error(s)\n", report.patch_diagnostics.error_count());
  return render_text(report);
}

std::vector<std::string> cases() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kDir)) {
    const std::string file = entry.path().filename().string();
    if (file.size() > 4 && file.ends_with(".xml") && !file.ends_with(".rpl.xml")) names.push_back(file.substr(0, file.size() - 4));
  }
  std::sort(names.begin(), names.end());
  return names;
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesExpectation) {
  const std::string name = GetParam();
  const std::string actual = run_case(name);
  const fs::path expected_path = kDir / (name + ".expected");
  if (std::getenv("CSL_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(expected_path, std::ios::binary) << actual;
    GTEST_SKIP() << "updated " << expected_path;
  }
  ASSERT_TRUE(fs::exists(expected_path)) << "missing " << expected_path << " (run with CSL_UPDATE_GOLDEN=1)";
  EXPECT_EQ(read(expected_path), actual);
}

INSTANTIATE_TEST_SUITE_P(Analysis, Golden, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string n = param_info.param;
                           std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
                           return n;
                         });

}  // namespace
}  // namespace csl::analysis
