// The analyses on the paper's figures and on nets with known answers, through the API.
#include <gtest/gtest.h>

#include "analysis/analyze.h"
#include "analysis/codes.h"
#include "tests/analysis/net_fixture.h"

namespace csl::analysis {
namespace {

using testing::ids;
using testing::iarc;
using testing::mission;
using testing::oarc;
using testing::state_from;
using testing::timer_arc;
using V = std::vector<std::string>;

std::size_t warnings(const AnalysisResult& r) {
  std::size_t n = 0;
  for (const Finding& f : r.findings) n += f.severity == Severity::Warning ? 1 : 0;
  return n;
}

TEST(AnalyzeExamples, PaperFiguresHaveNoWarningsAndAreExact) {
  for (const char* name : {"fig2-concurrent.xml", "fig3-sequencing.xml", "fig5-constrained-concurrency.xml",
                           "fig6-repeated-script.xml", "paper-example.xml"}) {
    SCOPED_TRACE(name);
    const std::string body = testing::example_body(name);
    ASSERT_FALSE(body.empty());
    AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
    EXPECT_EQ(warnings(r), 0U);
    EXPECT_TRUE(r.all_exact());
  }
}

TEST(AnalyzeExamples, Fig6TimerBelowAShortPeriodIsFine) {
  AnalysisOptions o;
  o.period = 600;  // a 10-minute Publisher period is longer than the 300 s timers
  AnalysisResult r = analyze(state_from(testing::example_body("fig6-repeated-script.xml")), o);
  EXPECT_EQ(ids(r, codes::kTimerBelowPeriod), (V{"W1", "W2"}));
}

TEST(Analyze, DeadTransitionAndDeadlockWithWitness) {
  std::string body = "<TRANSITION id=\"T1\"/><TRANSITION id=\"T2\"/>" + iarc("A1", "A", "T1", "done") +
                     oarc("A2", "T1", "B") + iarc("A3", "B", "T2", "done") + iarc("A4", "A", "T2", "done") +
                     oarc("A5", "T2", "C") + mission("A") + mission("B") + mission("C") +
                     "<TOKEN mid=\"A\" id=\"1\"/>";
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_TRUE(r.all_exact());
  EXPECT_EQ(ids(r, codes::kDeadTransition), (V{"T2"}));
  EXPECT_EQ(ids(r, codes::kNeverToken), (V{"C"}));
  ASSERT_EQ(ids(r, codes::kDeadlock), (V{"B"}));
  for (const Finding& f : r.findings) {
    if (f.code != codes::kDeadlock) continue;
    EXPECT_FALSE(f.approximate);
    ASSERT_FALSE(f.notes.empty());
    EXPECT_EQ(f.notes[0].message, "reached by: a task of mission A is done; T1 fires");
  }
}

TEST(Analyze, UnboundedGrowthWithCycle) {
  std::string body = "<TRANSITION id=\"T1\"/>" + iarc("A1", "A", "T1", "done") + oarc("A2", "T1", "A") +
                     oarc("A3", "T1", "B") + mission("A") + mission("B") + "<TOKEN mid=\"A\" id=\"1\"/>";
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_EQ(ids(r, codes::kUnbounded), (V{"B"}));
  EXPECT_EQ(ids(r, codes::kDeadTransition), V{});
  EXPECT_EQ(r.bounded, 1U);  // exact search cannot finish: the bounded one gives the claims
  EXPECT_EQ(ids(r, codes::kApproximate).size(), 1U);
}

TEST(Analyze, ConflictBetweenTwoTransitions) {
  std::string body = "<TRANSITION id=\"T1\"/><TRANSITION id=\"T2\"/>" + iarc("A1", "A", "T1", "done") +
                     oarc("A2", "T1", "B") + iarc("A3", "A", "T2", "done") + oarc("A4", "T2", "C") +
                     mission("A") + mission("B") + mission("C") + "<TOKEN mid=\"A\" id=\"1\"/>";
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_EQ(ids(r, codes::kConflict), (V{"T2"}));
  EXPECT_EQ(ids(r, codes::kDeadTransition), V{});
  EXPECT_EQ(ids(r, codes::kDeadlock), V{});
}

TEST(Analyze, TrackDoneNeverHolds) {
  std::string body = "<TRANSITION id=\"T1\"/>" + iarc("A1", "M1", "T1", "done") + oarc("A2", "T1", "M2") +
                     mission("M1", true) + mission("M2") + "<TOKEN mid=\"M1\" id=\"1\"/>";
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_EQ(ids(r, codes::kConditionNeverHolds), (V{"A1"}));
  EXPECT_EQ(ids(r, codes::kDeadTransition), (V{"T1"}));
}

TEST(Analyze, CancelledConditionIsInfo) {
  std::string body = "<TRANSITION id=\"T1\"/>" + iarc("A1", "A", "T1", "cancelled") + oarc("A2", "T1", "B") +
                     mission("A") + mission("B") + "<TOKEN mid=\"A\" id=\"1\"/>";
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_EQ(ids(r, codes::kCancelledNeedsRpl), (V{"A1"}));
  EXPECT_EQ(warnings(r), 0U);  // dead only until an RPL cancellation: notes
  EXPECT_EQ(ids(r, codes::kDeadTransition), (V{"T1"}));
}

TEST(Analyze, TimerOnEmptyMissionRemovesNothing) {
  std::string body = "<TRANSITION id=\"T\"/>" + timer_arc("W", "E", "T", 5) + oarc("O", "T", "B") + mission("E") +
                     mission("B");
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  EXPECT_EQ(ids(r, codes::kRemovesNothing), (V{"W"}));
  EXPECT_EQ(ids(r, codes::kDeadTransition), V{});
}

TEST(Analyze, BudgetExceededFallsBackSoundly) {
  // Many tokens and many missions: a tiny budget forces the structural fallback.
  std::string body = "<TRANSITION id=\"T1\"/><TRANSITION id=\"Dead\"/>" + iarc("A1", "A", "T1", "done") +
                     oarc("A2", "T1", "B") + iarc("A3", "B", "T1", "assigned") + oarc("A4", "T1", "A") +
                     iarc("A5", "C", "Dead", "done") + oarc("A6", "Dead", "A") + mission("A") + mission("B") +
                     mission("C", true);
  for (int i = 0; i < 6; ++i) body += "<TOKEN mid=\"A\" id=\"a" + std::to_string(i) + "\"/><TOKEN mid=\"B\" id=\"b" + std::to_string(i) + "\"/>";
  AnalysisOptions o;
  o.state_budget = 5;
  AnalysisResult r = analyze(state_from(body), o);
  EXPECT_EQ(r.structural, 1U);
  EXPECT_EQ(ids(r, codes::kDeadTransition), (V{"Dead"}));
  EXPECT_EQ(ids(r, codes::kNeverToken), (V{"C"}));
  EXPECT_EQ(ids(r, codes::kDeadlock), V{});  // not searched: said in the approximate note
  EXPECT_EQ(ids(r, codes::kApproximate).size(), 1U);
}

TEST(Analyze, FocusLimitsTheComponents) {
  std::string body = "<TRANSITION id=\"T1\"/><TRANSITION id=\"T2\"/>" + iarc("A1", "A", "T1", "done") +
                     iarc("A2", "C", "T2", "done") + mission("A") + mission("B") + mission("C", true);
  runtime::CslState s = state_from(body);
  AnalysisOptions o;
  o.focus_transitions = {s.net().find_transition("T2")};
  AnalysisResult r = analyze(s, o);
  EXPECT_EQ(r.components, 1U);
  EXPECT_EQ(ids(r, codes::kDeadTransition), (V{"T2"}));
}

TEST(Analyze, StrictTurnsWarningsIntoErrors) {
  std::string body = "<TRANSITION id=\"T1\"/>" + mission("A");
  AnalysisResult r = analyze(state_from(body), AnalysisOptions{});
  Diagnostics d;
  report(r, d, true);
  EXPECT_TRUE(d.has_errors());
  ASSERT_FALSE(d.all().empty());
  EXPECT_FALSE(d.all().front().code.empty());
}

}  // namespace
}  // namespace csl::analysis
