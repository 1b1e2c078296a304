// The mission nesting limit of a checked controller (ir/net_limits.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ir/checker.h"
#include "ir/net_limits.h"
#include "tests/ir/ast_builders.h"

namespace csl::ir {
namespace {
using namespace csl::testing;
using ::testing::HasSubstr;

// Composites n0 > n1 > ... nesting `levels` missions, the deepest a primitive.
ast::MclDocument nested(std::size_t levels) {
  ast::Element inner = mission("n" + std::to_string(levels - 1));
  for (std::size_t i = levels - 1; i-- > 0;) inner = composite("n" + std::to_string(i), {std::move(inner)});
  return mcl({std::move(inner)});
}

TEST(MissionNesting, AControllerNestingMissionsDeeperThanTheLimitIsAnError) {
  Diagnostics d;
  EXPECT_FALSE(check_mcl(nested(kDefaultMaxMissionDepth + 1), d));
  EXPECT_EQ(d.error_count(), 1u) << messages(d);
  EXPECT_THAT(messages(d), HasSubstr("MISSION 'n250' would be nested 251 levels deep; missions nest at most 250 levels"));
}

TEST(MissionNesting, AControllerAtExactlyTheLimitIsAccepted) {
  Diagnostics d;
  std::optional<LoadedController> loaded = check_mcl(nested(kDefaultMaxMissionDepth), d);
  ASSERT_TRUE(loaded) << messages(d);
  EXPECT_EQ(mission_depth(loaded->net, loaded->net.find_mission("n249")), kDefaultMaxMissionDepth);
}

TEST(MissionNesting, TheLimitIsAnOptionOfTheCheckAndTheLoadedControllerKeepsIt) {
  Diagnostics tight;
  EXPECT_FALSE(check_mcl(nested(101), tight, 100));
  EXPECT_FALSE(validate_mcl(nested(101), tight, 100));
  EXPECT_THAT(messages(tight), HasSubstr("MISSION 'n100' would be nested 101 levels deep; missions nest at most 100 levels"));
  Diagnostics wide;
  std::optional<LoadedController> loaded = check_mcl(nested(400), wide, 400);
  ASSERT_TRUE(loaded) << messages(wide);
  EXPECT_TRUE(validate_mcl(nested(400), wide, 400)) << messages(wide);
  EXPECT_EQ(loaded->net.max_depth(), 400u);
}

}  // namespace
}  // namespace csl::ir
