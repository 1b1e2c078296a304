#include "ir/net.h"

#include <gtest/gtest.h>

#include "ir/ast_dump.h"
#include "ir/checker.h"
#include "tests/ir/ast_builders.h"

namespace csl::ir {
namespace {
using namespace csl::testing;

Net sample() {
  Diagnostics d;
  auto loaded = check_mcl(mcl({composite("10", {transition("4"), iarc("5", "1", "4"), oarc("6", "4", "2"),
                                                mission("1"), mission("2")}),
                               mission("3"), iarc("7", "3", "4")}),
                          d);
  EXPECT_TRUE(loaded) << messages(d);
  return std::move(loaded->net);
}

std::string dump_of(const Net& net) { return ast::dump(ast::Document{to_document(net)}, false); }

TEST(Ids, TypedIdsDefaultToNone) {
  EXPECT_FALSE(MissionId().valid());
  EXPECT_EQ(MissionId::none().index, -1);
  EXPECT_EQ(std::hash<TaskId>{}(TaskId(3)), std::hash<TaskId>{}(TaskId(3)));
}

TEST(Net, RemoveMissionTakesSubtreeAndAttachedArcs) {
  Net net = sample();
  Removed removed = net.remove(*net.find("10"));
  EXPECT_EQ(removed.missions.size(), 3u);      // 1, 2, 10
  EXPECT_EQ(removed.transitions.size(), 1u);   // 4
  EXPECT_EQ(removed.input_arcs.size(), 2u);    // 5 and 7 (7 is declared outside but ends at 4)
  EXPECT_EQ(removed.output_arcs.size(), 1u);
  EXPECT_FALSE(net.find("7"));
  EXPECT_TRUE(net.find("3"));
}

TEST(Net, IdsAreNeverReusedAfterRemove) {
  Net net = sample();
  std::size_t before = net.mission_count();
  MissionId old = net.find_mission("3");
  net.remove(*net.find("3"));
  MissionId again = net.add_mission(MissionId::none(), "3", std::nullopt, visit_point(), {});
  EXPECT_NE(old, again);
  EXPECT_EQ(net.mission_count(), before + 1);
  EXPECT_FALSE(net.mission(old).alive);
}

TEST(Net, ReviveRestoresExactly) {
  Net net = sample();
  std::string before = dump_of(net);
  Removed removed = net.remove(*net.find("10"));
  EXPECT_NE(dump_of(net), before);
  net.revive(removed);
  EXPECT_EQ(dump_of(net), before);
}

TEST(Net, UnaddLastRollsBackAdd) {
  Net net = sample();
  std::string before = dump_of(net);
  TransitionId t = net.add_transition(MissionId::none(), "8", {});
  net.add_output_arc(MissionId::none(), "9", t, net.find_mission("3"), {});
  net.unadd_last(ElementKind::OutputArc);
  net.unadd_last(ElementKind::Transition);
  EXPECT_EQ(dump_of(net), before);
  EXPECT_FALSE(net.find("8"));
}

TEST(Net, ToDocumentUsesCanonicalOrder) {
  Net net = sample();
  std::string dump = dump_of(net);
  // root: IARC 7 before MISSION 10 and 3; inside 10: TRANSITION, IARC, OARC, MISSIONs.
  EXPECT_LT(dump.find("IARC id=7"), dump.find("MISSION mid=10")) << dump;
  EXPECT_LT(dump.find("TRANSITION id=4"), dump.find("IARC id=5")) << dump;
  EXPECT_LT(dump.find("OARC id=6"), dump.find("MISSION mid=1 primitive")) << dump;
}

TEST(Net, NaturalOrderComparesNumbersByValue) {
  EXPECT_TRUE(natural_less("2", "10"));
  EXPECT_FALSE(natural_less("10", "2"));
  EXPECT_TRUE(natural_less("a2", "a10"));
  EXPECT_TRUE(natural_less("a", "b"));
}

}  // namespace
}  // namespace csl::ir
