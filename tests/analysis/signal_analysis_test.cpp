// Signals in the analyses (docs/ANALYSIS.md, docs/SEMANTICS.md section 10): a signal is
// an environment move that can happen at any moment.
#include <gtest/gtest.h>

#include "analysis/analyze.h"
#include "analysis/codes.h"
#include "tests/analysis/net_fixture.h"

namespace csl::analysis {
namespace {

using testing::ids;
using testing::mission;
using testing::oarc;
using testing::state_from;
using V = std::vector<std::string>;

std::string signal_arc(const std::string& id, const std::string& m, const std::string& t,
                       const std::string& signal, bool clear = true) {
  return "<IARC id=\"" + id + "\" mission=\"" + m + "\" transition=\"" + t + "\"><CONDITION signal=\"" +
         signal + "\"/><ACTION remove=\"one\"" + (clear ? " clear=\"true\"" : "") + "/></IARC>";
}

TEST(SignalAnalysis, AControllerWhoseOnlyWayForwardIsASignalGetsANoteNotADeadWarning) {
  // A loiter (never done) moves on only when `intruder` is set. (Each time it is set
  // again T fires again, a signal arc needing no token: Chase may grow, a true warning.)
  const std::string body = "<TRANSITION id=\"T\"/>" + signal_arc("A", "Watch", "T", "intruder") +
                           oarc("O", "T", "Chase") + mission("Watch", true) + mission("Chase") +
                           "<TOKEN mid=\"Watch\" id=\"1\"/>";
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_TRUE(ids(r, codes::kDeadTransition).empty());
  EXPECT_TRUE(ids(r, codes::kNeverToken).empty());
  EXPECT_TRUE(ids(r, codes::kDeadlock).empty());
  EXPECT_TRUE(ids(r, codes::kConditionNeverHolds).empty());
  ASSERT_EQ(ids(r, codes::kSignalEnabled), (V{"T"}));
  for (const Finding& f : r.findings) {
    if (f.code != codes::kSignalEnabled) continue;
    EXPECT_EQ(f.severity, Severity::Note);
    EXPECT_NE(f.message.find("signal 'intruder'"), std::string::npos) << f.message;
  }
}

TEST(SignalAnalysis, WithoutTheSignalTheSameControllerWouldBeDead) {
  // The control case: the same net with a status condition that never holds (a loiter is
  // never done) is reported dead, so the test above can fail.
  const std::string body = "<TRANSITION id=\"T\"/>" + testing::iarc("A", "Watch", "T", "done") +
                           oarc("O", "T", "Chase") + mission("Watch", true) + mission("Chase") +
                           "<TOKEN mid=\"Watch\" id=\"1\"/>";
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_EQ(ids(r, codes::kDeadTransition), (V{"T"}));
}

TEST(SignalAnalysis, ASignalArcIsNoTimerBelowThePeriod) {
  const std::string body = "<TRANSITION id=\"T\"/>" + signal_arc("A", "M", "T", "s", false) +
                           oarc("O", "T", "N") + mission("M") + mission("N") + "<TOKEN mid=\"M\" id=\"1\"/>";
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_TRUE(ids(r, codes::kTimerBelowPeriod).empty());
}

}  // namespace
}  // namespace csl::analysis
