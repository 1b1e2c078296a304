// The pre-patch check: diff, cancellations, cascades, dead/enabled transitions, new
// findings, timing, and that the state is never changed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "analysis/codes.h"
#include "analysis/prepatch.h"
#include "analysis/prepatch_render.h"
#include "runtime/core/debug_serialize.h"
#include "tests/analysis/net_fixture.h"

namespace csl::analysis {
namespace {

using testing::iarc;
using testing::mission;
using testing::oarc;
using testing::rpl_from;
using testing::state_from;
using V = std::vector<std::string>;

std::string chain() {
  return "<TRANSITION id=\"T1\"/>" + iarc("A1", "A", "T1", "done") + oarc("A2", "T1", "B") + mission("A") +
         mission("B") + "<TOKEN mid=\"A\" id=\"1\"/>";
}

TEST(PrePatch, DeleteMissionCascadesAndKillsTransition) {
  runtime::CslState s = state_from(chain());
  const std::string dump = runtime::debug_serialize(s);
  PrePatchReport r = check_patch(s, rpl_from("<DELETE_ACTION id=\"A\" kind=\"MISSION\"/>"), PrePatchOptions{});
  EXPECT_EQ(runtime::debug_serialize(s), dump);  // the state is untouched
  ASSERT_TRUE(r.applies);
  EXPECT_EQ(r.cancelled_tasks, (V{"1"}));
  EXPECT_EQ(r.cascade_arcs, (V{"A1"}));
  EXPECT_EQ(r.became_dead, (V{"T1"}));
  ASSERT_GE(r.changes.size(), 2U);
  EXPECT_EQ(r.changes[0].kind, ElementChange::Kind::Deleted);
  EXPECT_EQ(r.changes[0].id, "A");
  EXPECT_FALSE(r.changes[0].cascade);
  EXPECT_EQ(r.timing_note, "no fleet: no timing estimate");
  EXPECT_GT(r.warning_count(), 0U);
  EXPECT_TRUE(should_reject(r, true));
  EXPECT_FALSE(should_reject(r, false));
}

TEST(PrePatch, AddTokenEnablesAtOnce) {
  std::string body = "<TRANSITION id=\"T1\"/>" + iarc("A1", "A", "T1", "todo") + oarc("A2", "T1", "B") +
                     mission("A") + mission("B");
  PrePatchReport r = check_patch(state_from(body), rpl_from("<ADD_ACTION><TOKEN mid=\"A\" id=\"9\"/></ADD_ACTION>"),
                                 PrePatchOptions{});
  ASSERT_TRUE(r.applies);
  EXPECT_EQ(r.enabled_now, (V{"T1"}));
  EXPECT_EQ(r.no_longer_dead, (V{"T1"}));
  EXPECT_EQ(r.became_dead, V{});
}

TEST(PrePatch, RejectedPatchReportsErrorsOnly) {
  PrePatchReport r = check_patch(state_from(chain()), rpl_from("<DELETE_ACTION id=\"Nope\"/>"), PrePatchOptions{});
  EXPECT_FALSE(r.applies);
  EXPECT_TRUE(r.patch_diagnostics.has_errors());
  EXPECT_TRUE(should_reject(r, false));
  Diagnostics d;
  report(r, d);
  EXPECT_TRUE(d.has_errors());
}

class FixedTiming : public TimingEstimator {
 public:
  std::optional<double> seconds_to_finish(const runtime::CslState& state) override {
    return 10.0 * static_cast<double>(state.token_count());
  }
};

TEST(PrePatch, TimingComesFromTheEstimator) {
  FixedTiming timing;
  PrePatchOptions o;
  o.timing = &timing;
  PrePatchReport r = check_patch(state_from(chain()), rpl_from("<ADD_ACTION><TOKEN mid=\"A\" id=\"2\"/></ADD_ACTION>"), o);
  ASSERT_TRUE(r.applies);
  EXPECT_EQ(r.seconds_before, 10.0);
  EXPECT_EQ(r.seconds_after, 20.0);
  EXPECT_NE(render_text(r).find("20.0 s to finish"), std::string::npos);
}

TEST(PrePatch, NewUnboundedGrowthIsANewFinding) {
  PrePatchReport r = check_patch(state_from(chain()), rpl_from("<ADD_ACTION><OARC id=\"Back\" transition=\"T1\" mission=\"A\"/></ADD_ACTION>"),
                                 PrePatchOptions{});
  ASSERT_TRUE(r.applies);
  bool unbounded = false;
  for (const Finding& f : r.new_findings) unbounded = unbounded || f.code == codes::kUnbounded;
  EXPECT_TRUE(unbounded);
}

TEST(PrePatch, JsonRendering) {
  PrePatchReport r = check_patch(state_from(chain()), rpl_from("<DELETE_ACTION id=\"A\" kind=\"MISSION\"/>"), PrePatchOptions{});
  nlohmann::json j = nlohmann::json::parse(render_json(r));
  EXPECT_TRUE(j["applies"].get<bool>());
  EXPECT_EQ(j["cancelled_tasks"], nlohmann::json::array({"1"}));
  EXPECT_EQ(j["became_dead"], nlohmann::json::array({"T1"}));
  EXPECT_TRUE(j["seconds_after"].is_null());
  EXPECT_EQ(j["timing"], "no fleet: no timing estimate");
}

}  // namespace
}  // namespace csl::analysis
