// The local search's savings and its kicks (docs/CCS.md, "The improved allocator at
// scale"): early_exit takes the moves of costing every candidate in full; a descent that
// scans only the changed plans ends where the full scan finds nothing more (both with
// either tie-break, "Idle vehicles"); the
// ruin-and-recreate kick returns valid allocations, keeps pinned steps and a last track
// task, and is deterministic; no move or kick puts a step after a track task; the kick's
// Auto ruins and recreates where the tasks are spread out.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "instances.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"

namespace csl::ccs {
namespace {

using testing::random_problem;
using testing::visit;

void expect_each_task_once(const Problem& p, const Allocation& a) {
  std::multiset<int> seen;
  for (const AgentPlan& plan : a.plans) {
    for (const PlanStep& s : plan.steps) seen.insert(s.task);
  }
  ASSERT_EQ(seen.size(), p.tasks.size());
  for (int t = 0; t < static_cast<int>(p.tasks.size()); ++t) EXPECT_EQ(seen.count(t), 1u) << t;
}

// A search that only its kicks end (no evaluation budget binds).
LocalSearchOptions unbudgeted(int kicks) {
  LocalSearchOptions options;
  options.max_evaluations = std::int64_t{1} << 60;
  options.kicks = kicks;
  return options;
}

TEST(LocalSearchSavings, EarlyExitTakesTheMovesOfCostingEveryCandidateInFull) {
  const DubinsCostModel model;
  struct Case {
    int agents, tasks;
    unsigned seed;
    TaskOrders prefixes;
  };
  for (const auto tie : {LocalSearchOptions::TieBreak::TotalCost,
                         LocalSearchOptions::TieBreak::LongestPlans}) {
    for (const Case& c :
         {Case{6, 60, 8, {}}, Case{3, 12, 4, {}}, Case{4, 30, 9, {{3}, {}, {7, 8}}}}) {
      const Problem p = random_problem(c.agents, c.tasks, c.seed);
      LocalSearchOptions in_full = unbudgeted(5);
      in_full.tie_break = tie;  // either tie-break's bounds skip only what it rejects
      in_full.early_exit = false;
      LocalSearchOptions exiting = in_full;
      exiting.early_exit = true;
      LocalSearchStats full_stats, exit_stats;
      const Allocation a = improved_allocate(p, model, c.prefixes, in_full, &full_stats);
      const Allocation b = improved_allocate(p, model, c.prefixes, exiting, &exit_stats);
      EXPECT_EQ(task_orders(a), task_orders(b)) << c.tasks;
      EXPECT_EQ(full_stats.moves, exit_stats.moves) << c.tasks;
      EXPECT_EQ(full_stats.passes, exit_stats.passes) << c.tasks;
      EXPECT_LT(exit_stats.evaluations, full_stats.evaluations) << c.tasks;
    }
  }
}

TEST(LocalSearchSavings, ADescentOverTheChangedPlansEndsWhereTheFullScanFindsNoMove) {
  // A move between two plans that did not change since their last scan, neither the
  // longest, was rejected then and would be again (the makespan only falls in a descent):
  // so the focused descent's end is a local optimum of every neighbourhood.
  const DubinsCostModel model;
  for (const auto tie : {LocalSearchOptions::TieBreak::TotalCost,
                         LocalSearchOptions::TieBreak::LongestPlans}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const Problem p = random_problem(6, 60, 30 + seed);  // above candidate_list_above
      LocalSearchOptions focused = unbudgeted(0);
      focused.tie_break = tie;  // either tie-break is separable by plan
      focused.only_changed_plans = true;
      LocalSearchStats focused_stats;
      const Allocation a = improved_allocate(p, model, {}, focused, &focused_stats);
      EXPECT_GT(focused_stats.moves, 0) << seed;
      LocalSearchOptions full = unbudgeted(0);
      full.tie_break = tie;
      full.only_changed_plans = false;
      LocalSearchStats full_stats;
      const Allocation b = improve_allocation(p, model, a, {}, full, &full_stats);
      EXPECT_EQ(full_stats.moves, 0) << seed;
      EXPECT_EQ(task_orders(a), task_orders(b)) << seed;
    }
  }
}

TEST(RuinRecreateKick, KeepsPinnedStepsFirstAndATrackTaskLastAndEveryTaskOnce) {
  const DubinsCostModel model;
  // A loiter (not a visit point) with pinned steps leaves the search without straight-line
  // bounds (every candidate is costed), so a small instance.
  Problem p = random_problem(4, 25, 1);
  std::vector<Task> tasks = p.tasks;
  sim::TaskGeometry loiter = visit(2500, 2500);
  loiter.kind = ir::PrimitiveKind::LoiterPoint;
  tasks.push_back(Task{"z-loiter", loiter});
  p = make_problem(p.agents, std::move(tasks));
  const TaskOrders prefixes = {{4, 9}, {}, {17}};
  LocalSearchOptions options;
  options.kick = LocalSearchOptions::Kick::RuinRecreate;
  options.max_evaluations = 100'000;
  LocalSearchStats stats;
  const Allocation a = improved_allocate(p, model, prefixes, options, &stats);
  expect_each_task_once(p, a);
  ASSERT_GE(a.plans[0].steps.size(), 2u);
  EXPECT_EQ(a.plans[0].steps[0].task, 4);
  EXPECT_EQ(a.plans[0].steps[1].task, 9);
  ASSERT_GE(a.plans[2].steps.size(), 1u);
  EXPECT_EQ(a.plans[2].steps[0].task, 17);
  for (const AgentPlan& plan : a.plans) {
    for (std::size_t k = 0; k + 1 < plan.steps.size(); ++k) {
      EXPECT_FALSE(never_ends(p.tasks[plan.steps[k].task].geometry.kind));
    }
  }
  EXPECT_GT(stats.kicks_improved, 0);
  EXPECT_FALSE(better(objective(greedy_allocate(p, model, prefixes)), objective(a)));
  // Its costs are the model's, step by step.
  EXPECT_EQ(task_orders(cost_orders(p, model, task_orders(a))), task_orders(a));
  EXPECT_DOUBLE_EQ(objective(cost_orders(p, model, task_orders(a))).makespan,
                   objective(a).makespan);
}

TEST(RuinRecreateKick, TheSameSeedGivesTheSameAllocation) {
  const DubinsCostModel model;
  for (const int tasks : {8, 60}) {
    const Problem p = random_problem(4, tasks, 5);
    LocalSearchOptions options;
    options.kick = LocalSearchOptions::Kick::RuinRecreate;
    options.max_evaluations = 40'000;
    const TaskOrders first = task_orders(improved_allocate(p, model, {}, options));
    EXPECT_EQ(task_orders(improved_allocate(p, model, {}, options)), first) << tasks;
    expect_each_task_once(p, improved_allocate(p, model, {}, options));
  }
}

TEST(LocalSearchKicks, AutoRuinsAndRecreatesWhereTheTasksAreSpreadOutAndMovesRunsElsewhere) {
  // 30 points in a 10 km square lie ~900 m apart, 6 turn radii (tasks_spread_out); in a
  // 2 km square ~180 m, about one.
  const DubinsCostModel model;
  for (const double side : {10000.0, 2000.0}) {
    const Problem p = random_problem(3, 30, 2, side);
    const bool spread = tasks_spread_out(p, model);
    EXPECT_EQ(spread, side > 5000) << side;
    LocalSearchOptions options;
    options.max_evaluations = 60'000;
    LocalSearchOptions moves = options;
    moves.kick = LocalSearchOptions::Kick::Moves;
    LocalSearchOptions ruin = options;
    ruin.kick = LocalSearchOptions::Kick::RuinRecreate;
    const TaskOrders by_moves = task_orders(improved_allocate(p, model, {}, moves));
    const TaskOrders by_ruin = task_orders(improved_allocate(p, model, {}, ruin));
    ASSERT_NE(by_moves, by_ruin) << side;  // so the check below tells them apart
    EXPECT_EQ(task_orders(improved_allocate(p, model, {}, options)), spread ? by_ruin : by_moves)
        << side;
  }
}

TEST(LocalSearchKicks, NeitherAMoveNorAKickPutsAStepAfterATrackTask) {
  // Plans that end with a loiter, one of them pinned (the vehicle is flying it): a kick
  // takes steps only from before a plan's track task and puts them only before it, and a
  // move onto the end of such a plan (a segment inserted, a tail exchanged) is refused.
  const DubinsCostModel model;
  for (const LocalSearchOptions::Kick kick :
       {LocalSearchOptions::Kick::Moves, LocalSearchOptions::Kick::RuinRecreate}) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
      Problem p = random_problem(3, 12, seed);
      std::vector<Task> tasks = p.tasks;
      for (int i = 0; i < 3; ++i) {
        sim::TaskGeometry loiter = visit(2000.0 + 3000.0 * i, 5000);
        loiter.kind = ir::PrimitiveKind::LoiterPoint;
        tasks.push_back(Task{testing::numbered('z', i), loiter});
      }
      p = make_problem(p.agents, std::move(tasks));
      const TaskOrders prefixes = {{}, {12}, {}};  // agent 1 is flying the first loiter
      LocalSearchOptions options;
      options.kick = kick;
      options.max_evaluations = 20'000;
      const Allocation a = improved_allocate(p, model, prefixes, options);
      // Three loiters end three plans: what the greedy could not place stays out.
      std::multiset<int> placed, by_greedy;
      for (const AgentPlan& plan : a.plans) {
        for (const PlanStep& step : plan.steps) placed.insert(step.task);
      }
      for (const AgentPlan& plan : greedy_allocate(p, model, prefixes).plans) {
        for (const PlanStep& step : plan.steps) by_greedy.insert(step.task);
      }
      EXPECT_EQ(placed, by_greedy) << seed;
      ASSERT_FALSE(a.plans[1].steps.empty());
      EXPECT_EQ(a.plans[1].steps[0].task, 12) << seed;
      for (const AgentPlan& plan : a.plans) {
        for (std::size_t k = 0; k + 1 < plan.steps.size(); ++k) {
          EXPECT_FALSE(never_ends(p.tasks[plan.steps[k].task].geometry.kind))
              << seed << " kick " << static_cast<int>(kick);
        }
      }
    }
  }
}

}  // namespace
}  // namespace csl::ccs
