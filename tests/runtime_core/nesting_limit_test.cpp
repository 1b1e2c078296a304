// The mission nesting limit on the resulting controller (ir/net_limits.h): a patch of flat
// ADDs, each one level under the last, is checked against it like a nested document.
#include <gmock/gmock.h>

#include <string>
#include <vector>

#include "ir/ast_dump.h"
#include "ir/checker.h"
#include "ir/net_limits.h"
#include "runtime/core/export.h"
#include "tests/runtime_core/helpers.h"

namespace csl::runtime::testing {
namespace {
using ::testing::HasSubstr;

// ADD c0 at the top level, then ADD c{i} into c{i-1}: no element is nested in the patch,
// but the controller it builds nests `levels` composites.
ast::RplProgram flat_chain(std::size_t levels) {
  std::vector<ast::Command> commands;
  commands.reserve(levels);
  for (std::size_t i = 0; i < levels; ++i) {
    std::optional<std::string> parent;
    if (i > 0) parent = "c" + std::to_string(i - 1);
    commands.push_back(add(composite("c" + std::to_string(i), {}), parent, static_cast<std::uint32_t>(i + 1)));
  }
  return rpl(std::move(commands));
}

std::string dump(const CslState& state) { return ast::dump(ast::Document{controller_document(state)}, false); }

TEST(MissionNesting, AFlatPatchNestingTenThousandLevelsIsRejectedAndTheStateIsUnchanged) {
  CslState state = load_or_die(mcl({mission("1"), token("1", "a")}));
  const std::string before = dump(state);
  PatchResult result = apply_patch(state, flat_chain(10'000), 0);
  EXPECT_FALSE(result.applied);
  EXPECT_THAT(messages(result.diagnostics), HasSubstr("MISSION 'c250' would be nested at least 251 levels deep; "
                                                      "missions nest at most 250 levels"));
  EXPECT_EQ(dump(state), before);
}

TEST(MissionNesting, APatchIsCheckedAgainstTheDepthOfTheControllerItAddsInto) {
  // The controller already nests 200 levels; a patch adding 51 more below is too deep
  // although the patch alone stays well within the limit.
  CslState state;
  ASSERT_TRUE(apply_patch(state, flat_chain(200), 0).applied);
  std::vector<ast::Command> deeper;
  for (std::size_t i = 200; i < 251; ++i) {
    deeper.push_back(add(composite("c" + std::to_string(i), {}), "c" + std::to_string(i - 1)));
  }
  const std::string before = dump(state);
  PatchResult result = apply_patch(state, rpl(std::move(deeper)), 0);
  EXPECT_FALSE(result.applied);
  EXPECT_THAT(messages(result.diagnostics), HasSubstr("command 51 (line 0): MISSION 'c250' would be nested 251 "
                                                      "levels deep"));
  EXPECT_EQ(dump(state), before);
}

TEST(MissionNesting, APatchReachingExactlyTheLimitApplies) {
  CslState state;
  PatchResult result = apply_patch(state, flat_chain(ir::kDefaultMaxMissionDepth), 0);
  ASSERT_TRUE(result.applied) << messages(result.diagnostics);
  EXPECT_EQ(ir::mission_depth(state.net(), state.net().find_mission("c249")), ir::kDefaultMaxMissionDepth);
}

TEST(MissionNesting, TheStandaloneCheckOfAPatchCountsTheLevelsItAdds) {
  Diagnostics diagnostics;
  EXPECT_FALSE(ir::check_rpl_standalone(flat_chain(10'000), diagnostics));
  EXPECT_THAT(messages(diagnostics), HasSubstr("command 251 (line 251): MISSION 'c250' would be nested at least "
                                               "251 levels deep"));
  Diagnostics fine;
  EXPECT_TRUE(ir::check_rpl_standalone(flat_chain(ir::kDefaultMaxMissionDepth), fine)) << messages(fine);
}

TEST(MissionNesting, PatchesAreCheckedAgainstTheLimitTheRunWasStartedWith) {
  CslState state = CslState::null_controller(300);
  ASSERT_TRUE(apply_patch(state, flat_chain(300), 0).applied);
  EXPECT_EQ(ir::mission_depth(state.net(), state.net().find_mission("c299")), 300u);
  CslState tight = CslState::null_controller(300);
  PatchResult result = apply_patch(tight, flat_chain(301), 0);
  EXPECT_FALSE(result.applied);
  EXPECT_THAT(messages(result.diagnostics), HasSubstr("missions nest at most 300 levels (--max-depth)"));
}

}  // namespace
}  // namespace csl::runtime::testing
