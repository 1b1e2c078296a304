// check_rpl_standalone: what an RPL program can be checked for without a controller.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ir/checker.h"
#include "ir/checker_messages.h"
#include "tests/ir/ast_builders.h"

namespace csl::ir {
namespace {
using namespace csl::testing;
using ::testing::HasSubstr;

std::string check(const ast::RplProgram& p) {
  Diagnostics d;
  bool ok = check_rpl_standalone(p, d);
  EXPECT_EQ(ok, !d.has_errors());
  return messages(d);
}

TEST(RplStandalone, UpdateIdMustEqualChildId) {
  EXPECT_THAT(check(rpl({update("7", mission_node("8"), 3)})),
              HasSubstr("command 1 (line 3): UPDATE_ACTION id '7' differs from its MISSION mid '8'"));
  EXPECT_THAT(check(rpl({update("5", iarc_node("6", "1", "4"))})), HasSubstr("differs from its IARC id '6'"));
}

TEST(RplStandalone, UpdateMissionMustBePrimitive) {
  ast::Mission m = mission_node("7");
  m.primitive.reset();
  EXPECT_THAT(check(rpl({update("7", m)})), HasSubstr("UPDATE_ACTION replaces a primitive mission"));
}

TEST(RplStandalone, PrimitivesAreChecked) {
  EXPECT_THAT(check(rpl({add(mission("7", primitive(Behavior::Travel, 0, {{100, 0}})))})),
              HasSubstr("latitude must be in [-90, 90]"));
}

TEST(RplStandalone, AddedSubtreeIsConsistent) {
  std::string e = check(rpl({add(composite("10", {mission("1"), mission("1"), composite("11", {}),
                                                  transition("4"), iarc("5", "11", "4")}))}));
  EXPECT_THAT(e, HasSubstr("duplicate id '1'"));
  EXPECT_THAT(e, HasSubstr("IARC '5' connects composite mission '11'"));
}

TEST(RplStandalone, ReferencesOutsideTheSubtreeAreNotErrors) {
  EXPECT_EQ(check(rpl({add(iarc("5", "1", "4")), add(composite("10", {oarc("6", "4", "2")}))})), "");
}

TEST(RplStandalone, TokenTakesNoParent) {
  EXPECT_THAT(check(rpl({add(token("1", "3"), std::string("10"))})), HasSubstr("ADD_ACTION of a TOKEN takes no parent"));
}

TEST(Messages, EditDistanceIsCapped) {
  EXPECT_EQ(edit_distance("99", "9", 1), 1u);
  EXPECT_EQ(edit_distance("abc", "xyz", 1), 2u);
}

TEST(Messages, LongListsAreShortened) {
  std::vector<std::string> ids;
  for (int i = 1; i <= 20; ++i) ids.push_back(std::to_string(i));
  EXPECT_EQ(known_ids_hint("missions", "zz", ids, 3), "; missions here are: 1, 2, 3, ... (20 in all)");
}

}  // namespace
}  // namespace csl::ir
