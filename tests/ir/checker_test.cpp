// The structure checker (docs/SEMANTICS.md section 2), one test per rule.
#include "ir/checker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/ir/ast_builders.h"

namespace csl::ir {
namespace {
using namespace csl::testing;
using ::testing::HasSubstr;

std::string errors_of(const ast::MclDocument& doc) {
  Diagnostics d;
  auto loaded = check_mcl(doc, d);
  EXPECT_EQ(loaded.has_value(), !d.has_errors());
  return messages(d);
}

TEST(Checker, AcceptsThePapersExample) {
  Diagnostics d;
  auto loaded = check_mcl(mcl({mission("7"), token("7", "352")}), d);
  ASSERT_TRUE(loaded) << messages(d);
  ASSERT_EQ(loaded->tasks.size(), 1u);
  EXPECT_EQ(loaded->tasks[0].id, "352");
  EXPECT_TRUE(loaded->tasks[0].token);
  EXPECT_EQ(loaded->net.mission(loaded->tasks[0].mission).id, "7");
}

TEST(Checker, UnknownMissionListsKnownIdsAndSuggestsNearest) {
  std::string e = errors_of(mcl({mission("1"), mission("north"), mission("9"), transition("4"), iarc("5", "nort", "4")}));
  EXPECT_THAT(e, HasSubstr("unknown mission 'nort' in IARC '5'; primitive missions here are: 1, 9, north; did you mean 'north'?"));
}

TEST(Checker, UnknownTransitionIsReported) {
  std::string e = errors_of(mcl({mission("1"), iarc("5", "1", "4")}));
  EXPECT_THAT(e, HasSubstr("unknown transition '4' in IARC '5'; there are no transitions"));
}

TEST(Checker, DuplicateIdNamesFirstDeclaration) {
  Diagnostics d;
  auto loaded = check_mcl(mcl({transition("4", 3), mission("4", visit_point(), 7)}), d);
  EXPECT_FALSE(loaded);
  ASSERT_EQ(d.error_count(), 1u);
  EXPECT_EQ(d.all()[0].message, "duplicate id '4': already used by TRANSITION at 3:1");
  EXPECT_EQ(d.all()[0].location.line, 7u);
  ASSERT_EQ(d.all()[0].notes.size(), 1u);
  EXPECT_EQ(d.all()[0].notes[0].location.line, 3u);
}

TEST(Checker, ElementIdsShareOneSpaceAtAnyDepth) {
  std::string e = errors_of(mcl({composite("10", {mission("1", visit_point(), 2)}), oarc("1", "t", "x", 5), transition("t")}));
  EXPECT_THAT(e, HasSubstr("duplicate id '1': already used by MISSION at 2:1"));
}

TEST(Checker, ArcOnCompositeMissionIsError) {
  std::string e = errors_of(mcl({composite("10", {mission("1")}), transition("4"), iarc("5", "10", "4")}));
  EXPECT_THAT(e, HasSubstr("IARC '5' connects composite mission '10'; arcs connect primitive missions"));
  e = errors_of(mcl({composite("10", {mission("1")}), transition("4"), oarc("6", "4", "10")}));
  EXPECT_THAT(e, HasSubstr("OARC '6' connects composite mission '10'"));
}

TEST(Checker, ReferenceOfWrongKindIsError) {
  std::string e = errors_of(mcl({mission("1"), transition("4"), iarc("5", "4", "1")}));
  EXPECT_THAT(e, HasSubstr("'4' in IARC '5' is a TRANSITION, not a mission"));
  EXPECT_THAT(e, HasSubstr("'1' in IARC '5' is a MISSION, not a transition"));
}

TEST(Checker, ReferencesResolveAtAnyDepth) {
  Diagnostics d;
  auto loaded = check_mcl(mcl({iarc("5", "1", "4"), composite("10", {composite("11", {mission("1"), transition("4")}),
                                                                    oarc("6", "4", "2")}),
                               mission("2")}),
                          d);
  EXPECT_TRUE(loaded) << messages(d);
}

TEST(Checker, TokenInMissingMissionIsError) {
  EXPECT_THAT(errors_of(mcl({mission("1"), token("8", "352")})),
              HasSubstr("unknown mission '8' in TOKEN '352'; primitive missions here are: 1"));
}

TEST(Checker, TokenInCompositeMissionIsError) {
  EXPECT_THAT(errors_of(mcl({composite("10", {mission("1")}), task("10", "352")})),
              HasSubstr("TASK '352' is in composite mission '10'; a composite mission is a scope and holds no tasks"));
}

TEST(Checker, TokenInsideCompositeIsMisplaced) {
  EXPECT_THAT(errors_of(mcl({composite("10", {mission("1"), token("1", "3")})})),
              HasSubstr("TOKEN '3' is not allowed inside MISSION '10'"));
}

TEST(Checker, DuplicateTaskIdsAreErrors) {
  Diagnostics d;
  EXPECT_FALSE(check_mcl(mcl({mission("1"), token("1", "3", 4), task("1", "3", 5)}), d));
  EXPECT_THAT(messages(d), HasSubstr("duplicate task id '3': already used by TOKEN at 4:1"));
  EXPECT_EQ(d.all()[0].notes.size(), 1u);
}

TEST(Checker, TaskIdsAreTheirOwnSpace) {
  Diagnostics d;
  EXPECT_TRUE(check_mcl(mcl({mission("1"), token("1", "1")}), d)) << messages(d);
}

TEST(Checker, TimerMustBePositive) {
  EXPECT_THAT(errors_of(mcl({mission("1"), transition("4"), timer_arc("5", "1", "4", 0)})),
              HasSubstr("IARC '5': the timer must be a positive number of seconds"));
}

TEST(Checker, ReportsEveryProblem) {
  Diagnostics d;
  check_mcl(mcl({mission("1", primitive(Behavior::Travel, 0, {})), iarc("5", "99", "4"), token("8", "3"),
                 mission("1")}),
            d);
  EXPECT_GE(d.error_count(), 5u) << messages(d);
}

TEST(Checker, LoadOrderIsCanonical) {
  Diagnostics d;
  auto loaded = check_mcl(mcl({task("1", "b"), token("1", "a"),
                               composite("10", {mission("2"), transition("t2")}), mission("1"), transition("t1")}),
                          d);
  ASSERT_TRUE(loaded) << messages(d);
  // Transitions: the root's first, then those inside missions.
  EXPECT_EQ(loaded->net.transition(TransitionId(0)).id, "t1");
  EXPECT_EQ(loaded->net.transition(TransitionId(1)).id, "t2");
  // Missions: in document order at each scope, parents before children.
  EXPECT_EQ(loaded->net.mission(MissionId(0)).id, "10");
  EXPECT_EQ(loaded->net.mission(MissionId(1)).id, "2");
  EXPECT_EQ(loaded->net.mission(MissionId(2)).id, "1");
  // Tokens, then tasks.
  EXPECT_EQ(loaded->tasks[0].id, "a");
  EXPECT_EQ(loaded->tasks[1].id, "b");
}

}  // namespace
}  // namespace csl::ir
