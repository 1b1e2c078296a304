// Signal conditions, `clear` and `at signal` placement (docs/SEMANTICS.md section 10),
// on the pure core.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "frontend/load.h"
#include "runtime/core/debug_serialize.h"
#include "runtime/core/export.h"
#include "runtime/core/firing.h"
#include "runtime/core/patch.h"

namespace csl::runtime {
namespace {

CslState load_text(const std::string& text) {
  SourceManager sources;
  Diagnostics diags;
  const SourceId id = sources.add("test.csl", text);
  auto doc = frontend::parse(sources, id, diags, frontend::Syntax::Text);
  EXPECT_TRUE(doc) << text;
  auto state = CslState::load(std::get<ast::MclDocument>(doc->body), 0, diags);
  EXPECT_TRUE(state) << text;
  return state ? std::move(*state) : CslState();
}

void set(CslState& state, const std::string& name, bool value,
         std::optional<GeoPoint> point = std::nullopt, double now = 0) {
  ASSERT_FALSE(signal_update_error(SignalUpdate{name, value, point, "test", {}}));
  apply_signal(state, SignalUpdate{name, value, point, "test", {}}, now);
}

constexpr const char* kSeen = R"(mcl {
  transition t;
  iarc a: S -> t when signal s remove one CLEAR;
  oarc o: t -> L;
  mission S = loiter point (35.7, -120.7);
  mission L = visit point at signal s;
  token 1 in S;
}
)";

std::string seen(bool clear) {
  std::string text = kSeen;
  text.replace(text.find("CLEAR"), 5, clear ? "clear" : "");
  return text;
}

TEST(SignalFiring, ASignalConditionHoldsWhileTheSignalIsSet) {
  CslState state = load_text(seen(false));
  const auto t = state.net().find_transition("t");
  EXPECT_FALSE(is_enabled(state, t, 0)) << "a signal never set is false";
  set(state, "s", true, GeoPoint{35.71, -120.71});
  EXPECT_TRUE(is_enabled(state, t, 0));
  set(state, "s", false);
  EXPECT_FALSE(is_enabled(state, t, 0));
}

TEST(SignalFiring, WithoutClearTheSignalStaysSetAndTheTransitionFiresAgain) {
  CslState state = load_text(seen(false));
  set(state, "s", true, GeoPoint{35.71, -120.71});
  EXPECT_EQ(fire(state, 0).size(), 1u);
  EXPECT_TRUE(state.signal_set("s"));
  EXPECT_EQ(fire(state, 0.25).size(), 1u);
  EXPECT_EQ(state.task_count(), 3u);
}

TEST(SignalFiring, ClearConsumesTheSignalAfterTheFiringStep) {
  CslState state = load_text(seen(true));
  set(state, "s", true, GeoPoint{35.71, -120.71});
  std::vector<SignalChange> changes;
  ASSERT_EQ(fire(state, 0.5, 1, &changes).size(), 1u);
  EXPECT_FALSE(state.signal_set("s"));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_TRUE(changes[0].by_firing);
  EXPECT_EQ(changes[0].source, "firing t");
  EXPECT_TRUE(fire(state, 0.75).empty());
}

TEST(SignalFiring, EveryFiringOfAStepSeesTheSignalAsAtTheStepsStart) {
  CslState state = load_text(R"(mcl {
  transition t; transition u;
  iarc a: S -> t when signal s remove one clear;
  iarc b: S -> u when signal s remove one clear;
  mission S = loiter point (35.7, -120.7);
  token 1 in S;
}
)");
  set(state, "s", true);
  EXPECT_EQ(fire(state, 0, 2).size(), 2u) << "the first clear must not disable the second";
  EXPECT_FALSE(state.signal_set("s"));
}

TEST(SignalFiring, TheTaskTakesTheSignalsPointAndKeepsIt) {
  CslState state = load_text(seen(true));
  set(state, "s", true, GeoPoint{35.71, -120.71});
  ASSERT_EQ(fire(state, 0).size(), 1u);
  const TaskEntry& look = state.task(TaskId(1));  // 0 is the initial token's task
  ASSERT_TRUE(look.placed_at);
  EXPECT_EQ(*look.placed_at, (GeoPoint{35.71, -120.71}));
  set(state, "s", true, GeoPoint{10, 20});  // a later sighting does not move it
  EXPECT_EQ(*look.placed_at, (GeoPoint{35.71, -120.71}));
  const ir::TaskState published = task_state(state, 0);
  ASSERT_TRUE(published.tasks[1].definition);
  EXPECT_FALSE(published.tasks[1].definition->at_signal);
  ASSERT_EQ(published.tasks[1].definition->points.size(), 1u);
  EXPECT_DOUBLE_EQ(published.tasks[1].definition->points[0].lon, -120.71);
}

TEST(SignalFiring, ATransitionThatWouldPlaceATaskAtASignalWithoutAPointWaits) {
  CslState state = load_text(seen(true));
  set(state, "s", true);  // set, but nowhere
  EXPECT_FALSE(is_enabled(state, state.net().find_transition("t"), 0));
  set(state, "s", true, GeoPoint{1, 2});
  EXPECT_TRUE(is_enabled(state, state.net().find_transition("t"), 0));
}

TEST(SignalFiring, AChangeIsAChangeOfValueOrPointAndAClearKeepsThePoint) {
  CslState state;
  EXPECT_FALSE(apply_signal(state, SignalUpdate{"s", false, std::nullopt, "x", {}}, 0));
  EXPECT_TRUE(apply_signal(state, SignalUpdate{"s", true, GeoPoint{1, 2}, "x", {}}, 0));
  EXPECT_FALSE(apply_signal(state, SignalUpdate{"s", true, GeoPoint{1, 2}, "y", {}}, 1));
  EXPECT_FALSE(apply_signal(state, SignalUpdate{"s", true, std::nullopt, "y", {}}, 1));
  auto cleared = apply_signal(state, SignalUpdate{"s", false, std::nullopt, "y", {}}, 2);
  ASSERT_TRUE(cleared);
  ASSERT_TRUE(cleared->point);
  EXPECT_EQ(*state.signal("s")->point, (GeoPoint{1, 2}));
  EXPECT_EQ(state.signal("s")->source, "y");
}

TEST(SignalFiring, UpdatesWithBadNamesOrCoordinatesAreRefused) {
  EXPECT_TRUE(signal_update_error(SignalUpdate{"a b", true, std::nullopt, "x", {}}));
  EXPECT_TRUE(signal_update_error(SignalUpdate{"9a", true, std::nullopt, "x", {}}));
  EXPECT_TRUE(signal_update_error(SignalUpdate{"s", true, GeoPoint{std::nan(""), 0}, "x", {}}));
  EXPECT_TRUE(signal_update_error(SignalUpdate{"s", true, GeoPoint{0, std::numeric_limits<double>::infinity()}, "x", {}}));
  EXPECT_TRUE(signal_update_error(SignalUpdate{"s", true, GeoPoint{-90.5, 0}, "x", {}}));
  EXPECT_FALSE(signal_update_error(SignalUpdate{"_s1", true, GeoPoint{-90, 180}, "x", {}}));
}

TEST(SignalFiring, APatchAddsUpdatesAndDeletesSignalArcsAndARejectedOneChangesNothing) {
  CslState state = load_text(seen(true));
  set(state, "s", true, GeoPoint{1, 2});
  SourceManager sources;
  Diagnostics diags;
  const SourceId id = sources.add("p.csl", R"(rpl {
  update iarc a: S -> t when done remove one;
  add mission M = visit point (1, 2);
  add token 9 in L;
  delete mission nothing;
}
)");
  auto doc = frontend::parse(sources, id, diags, frontend::Syntax::Text);
  ASSERT_TRUE(doc);
  const std::string before = debug_serialize(state);
  EXPECT_FALSE(apply_patch(state, std::get<ast::RplProgram>(doc->body), 1).applied);
  EXPECT_EQ(debug_serialize(state), before);
  const SourceId ok = sources.add("q.csl", R"(rpl {
  update iarc a: S -> t when signal other remove all;
  add token 9 in L;
}
)");
  auto good = frontend::parse(sources, ok, diags, frontend::Syntax::Text);
  ASSERT_TRUE(good);
  ASSERT_TRUE(apply_patch(state, std::get<ast::RplProgram>(good->body), 1).applied);
  EXPECT_FALSE(is_enabled(state, state.net().find_transition("t"), 1)) << "now reads 'other'";
  // A task RPL creates in an `at signal` mission takes the signal's point then.
  ASSERT_TRUE(state.task(state.find_task("9")).placed_at);
  EXPECT_EQ(*state.task(state.find_task("9")).placed_at, (GeoPoint{1, 2}));
}

}  // namespace
}  // namespace csl::runtime
