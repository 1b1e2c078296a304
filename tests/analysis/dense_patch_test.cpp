// Warnings of dense controllers stay bounded: one conflict per pair of transitions (not
// per pair and shared mission), and a component too costly to search is analysed
// approximately, quickly, and says so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "analysis/analyze.h"
#include "analysis/codes.h"
#include "analysis/prepatch.h"
#include "tests/analysis/net_fixture.h"

namespace csl::analysis {
namespace {
using ::testing::HasSubstr;
using testing::iarc;
using testing::mission;
using testing::oarc;
using testing::rpl_from;
using testing::state_from;

// n missions with a token each, and n transitions each taking from every mission.
std::string dense_body(int n, bool as_patch) {
  std::string body;
  auto add = [&](const std::string& e) { body += as_patch ? "<ADD_ACTION>" + e + "</ADD_ACTION>" : e; };
  for (int m = 0; m < n; ++m) add(mission("m" + std::to_string(m)));
  for (int t = 0; t < n; ++t) {
    const std::string id = "t" + std::to_string(t);
    add("<TRANSITION id=\"" + id + "\"/>");
    for (int m = 0; m < n; ++m) add(iarc("i" + id + "_" + std::to_string(m), "m" + std::to_string(m), id, "done"));
    add(oarc("o" + id, id, "m" + std::to_string((t + 1) % n)));
  }
  for (int m = 0; m < n; ++m) add("<TOKEN mid=\"m" + std::to_string(m) + "\" id=\"k" + std::to_string(m) + "\"/>");
  return body;
}

std::size_t conflicts(const std::vector<Finding>& findings) {
  std::size_t n = 0;
  for (const Finding& f : findings) n += f.code == codes::kConflict ? 1 : 0;
  return n;
}

TEST(DenseControllers, OneConflictWarningPerPairOfTransitionsNamingTheSharedMissions) {
  // 3 transitions sharing 7 missions: 3 pairs, not 21 warnings.
  AnalysisResult r = analyze(state_from(dense_body(3, false)), AnalysisOptions{});
  EXPECT_EQ(conflicts(r.findings), 3u);
  std::string body = dense_body(7, false);
  AnalysisResult wide = analyze(state_from(body), AnalysisOptions{});
  EXPECT_EQ(conflicts(wide.findings), 21u);
  for (const Finding& f : wide.findings) {
    if (f.code == codes::kConflict) {
      EXPECT_THAT(f.message, HasSubstr("missions m0, m1, m2, m3, m4 and 2 more"));
    }
  }
}

TEST(DenseControllers, APrePatchCheckOfADenseJoinIsQuickAndMarkedApproximate) {
  auto start = std::chrono::steady_clock::now();
  PrePatchReport report = check_patch(runtime::CslState(), rpl_from(dense_body(60, true)), PrePatchOptions{});
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(report.applies);
  EXPECT_TRUE(report.approximate);
  EXPECT_EQ(conflicts(report.new_findings), 60u * 59u / 2u);  // 1,770, not 106,200
  EXPECT_LT(seconds, 2.0);  // 3 s and 359 MB before (about 0.2 s here, on a shared machine)
}

}  // namespace
}  // namespace csl::analysis
