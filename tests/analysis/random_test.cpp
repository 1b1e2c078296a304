// Randomized check: simulated runs of generated nets (random environment moves and the
// real runtime::fire) never fire a transition the analysis called dead, and never give a
// token to a mission it said never holds one.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <random>

#include "analysis/codes.h"
#include "runtime/core/ccs.h"
#include "runtime/core/firing.h"
#include "tests/analysis/net_fixture.h"

namespace csl::analysis {
namespace {

RC_GTEST_PROP(AnalysisRandom, DeadTransitionsNeverFireInSimulatedRuns, ()) {
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  std::mt19937 rng(seed);
  runtime::CslState state = testing::state_from(testing::random_net(rng));
  const AnalysisResult result = analyze(state, AnalysisOptions{});
  const std::vector<std::string> dead = testing::ids(result, codes::kDeadTransition);
  const std::vector<std::string> never = testing::ids(result, codes::kNeverToken);
  double now = 0;
  for (int step = 0; step < 150; ++step) {
    now += 0.25;
    const std::size_t moves = std::uniform_int_distribution<std::size_t>(0, 2)(rng);
    for (std::size_t k = 0; k < moves && state.task_count() > 0; ++k) {
      const ir::TaskId id(static_cast<std::int32_t>(
          std::uniform_int_distribution<std::size_t>(0, state.task_count() - 1)(rng)));
      const runtime::TaskEntry& task = state.task(id);
      const bool track = state.net().mission(task.mission).primitive->behavior == ir::Behavior::Track;
      ir::TaskRecord record;
      record.id = task.id;
      record.mission = task.mission_id;
      record.agent_id = "uav1";
      if (task.status == ir::TaskStatus::Todo) {
        record.status = ir::TaskStatus::Assigned;
      } else if (task.status == ir::TaskStatus::Assigned) {
        record.status = (!track && rng() % 2 == 0) ? ir::TaskStatus::Done : ir::TaskStatus::Todo;
        if (record.status == ir::TaskStatus::Todo) record.agent_id.clear();
      } else {
        continue;
      }
      runtime::CcsReport report;
      report.task_updates.push_back(record);
      runtime::apply_ccs_report(state, report, now);
    }
    for (const runtime::Firing& firing : runtime::fire(state, now)) {
      RC_ASSERT(std::find(dead.begin(), dead.end(), firing.transition_id) == dead.end());
    }
    for (const std::string& m : never) {
      RC_ASSERT(state.tokens(state.net().find_mission(m)).total == 0U);
    }
  }
}

}  // namespace
}  // namespace csl::analysis
