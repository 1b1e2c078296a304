// The improved allocator and the lower bound at scale (docs/CCS.md, "A lower bound at
// scale", "A time budget"): what every allocation must satisfy whatever stopped the
// search, the time budget, determinism, and the bound's parts.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <set>

#include "instances.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/lower_bound.h"
#include "sim/geometry/dubins.h"

namespace csl::ccs {
namespace {

using testing::random_problem;
using testing::visit;

// Every task in exactly one plan; every step costs the Dubins path the vehicle flies from
// the previous step's end (the first from the agent's pose), ends where that path ends,
// and completes at the cumulative metres over the speed.
void expect_a_flyable_allocation(const Problem& p, const Allocation& a) {
  std::multiset<int> seen;
  ASSERT_EQ(a.plans.size(), p.agents.size());
  for (std::size_t i = 0; i < a.plans.size(); ++i) {
    const Agent& agent = p.agents[i];
    sim::Pose at = agent.pose;
    double metres = 0;
    for (const PlanStep& step : a.plans[i].steps) {
      seen.insert(step.task);
      const sim::PointPath path =
          sim::dubins_to_point(at, p.tasks[step.task].geometry.points.front(), agent.turn_radius);
      EXPECT_NEAR(step.cost, path.length, 1e-9 * path.length);
      metres += path.length;
      EXPECT_NEAR(step.completion_time, metres / agent.speed, 1e-9 * metres);
      at = path.end;
      EXPECT_NEAR(step.end.heading, at.heading, 1e-12);
    }
  }
  ASSERT_EQ(seen.size(), p.tasks.size());
  for (int t = 0; t < static_cast<int>(p.tasks.size()); ++t) EXPECT_EQ(seen.count(t), 1u) << t;
}

TEST(LocalSearchAtScale, AssignsEveryTaskOnceAtItsDubinsCostWhateverStopsIt) {
  const DubinsCostModel model;
  const Problem p = random_problem(6, 60, 5);  // above candidate_list_above
  LocalSearchOptions by_evaluations;
  by_evaluations.max_evaluations = 50'000;
  LocalSearchOptions by_time;
  by_time.time_budget_seconds = 0.01;
  by_time.kicks = 1'000'000;
  const double greedy = objective(greedy_allocate(p, model)).makespan;
  for (const LocalSearchOptions& options : {by_evaluations, by_time}) {
    const Allocation a = improved_allocate(p, model, {}, options);
    expect_a_flyable_allocation(p, a);
    EXPECT_LE(objective(a).makespan, greedy);
  }
}

TEST(LocalSearchAtScale, StopsAtItsTimeBudgetOnEitherClock) {
  const DubinsCostModel model;
  const Problem p = random_problem(20, 200, 6);
  for (const bool cpu : {false, true}) {
    LocalSearchOptions options;
    options.max_evaluations = std::int64_t{1} << 60;
    options.kicks = 1'000'000;  // only the clock ends this search
    options.time_budget_seconds = 0.02;
    options.time_budget_cpu = cpu;
    LocalSearchStats stats;
    const auto start = std::chrono::steady_clock::now();
    const Allocation a = improved_allocate(p, model, {}, options, &stats);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(stats.out_of_time) << cpu;
    // Generous for a loaded machine (the clock is read every 256 evaluations, ~0.1 ms of
    // work); without the budget this search runs for minutes.
    EXPECT_LT(seconds, 0.02 + 2.0) << cpu;
    expect_a_flyable_allocation(p, a);
  }
}

TEST(LocalSearchAtScale, AnExpiredBudgetReturnsTheGreedyUnsearched) {
  const DubinsCostModel model;
  const Problem p = random_problem(6, 60, 7);
  LocalSearchOptions options;
  options.time_budget_seconds = 1e-12;
  LocalSearchStats stats;
  const Allocation a = improved_allocate(p, model, {}, options, &stats);
  EXPECT_TRUE(stats.out_of_time);
  EXPECT_EQ(stats.moves, 0);
  EXPECT_EQ(stats.passes, 0);
  EXPECT_EQ(task_orders(a), task_orders(greedy_allocate(p, model)));
}

TEST(LocalSearchAtScale, WithoutATimeBudgetTheSameSeedGivesTheSameAllocation) {
  const DubinsCostModel model;
  const Problem p = random_problem(6, 60, 8);
  LocalSearchOptions options;
  options.max_evaluations = 100'000;
  LocalSearchStats first, second;
  const Allocation a = improved_allocate(p, model, {}, options, &first);
  const Allocation b = improved_allocate(p, model, {}, options, &second);
  EXPECT_FALSE(first.out_of_time);
  EXPECT_EQ(task_orders(a), task_orders(b));
  EXPECT_EQ(first.evaluations, second.evaluations);
  options.seed += 1;  // another seed searches differently
  EXPECT_NE(task_orders(improved_allocate(p, model, {}, options)), task_orders(a));
}

TEST(LocalSearchAtScale, CandidateListsGatherTheMovesOfTheFullScanInItsOrder) {
  // Every task near every other: the moves gathered from the near tasks' positions must be
  // those of the scan over every position (neighbours = 0: no lists), in the same order,
  // so the search takes the same moves and costs the same candidates.
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Problem p = random_problem(5, 50, 20 + seed);  // above candidate_list_above
    LocalSearchOptions scanned;
    scanned.max_evaluations = 100'000;
    scanned.neighbours = 0;
    LocalSearchOptions listed = scanned;
    listed.neighbours = static_cast<int>(p.tasks.size());
    LocalSearchStats by_scan, by_lists;
    const Allocation a = improved_allocate(p, model, {}, scanned, &by_scan);
    const Allocation b = improved_allocate(p, model, {}, listed, &by_lists);
    EXPECT_EQ(task_orders(a), task_orders(b)) << seed;
    EXPECT_EQ(by_scan.evaluations, by_lists.evaluations) << seed;
    EXPECT_EQ(by_scan.moves, by_lists.moves) << seed;
    EXPECT_GT(by_lists.moves, 0) << seed;
  }
}

TEST(LocalSearchAtScale, ItsQuickBoundsCostTheCandidatesTheFullBoundsCost) {
  // The O(1) bounds of tail exchanges, insertions, swaps and reversals (before a candidate
  // is built) and the candidate lists' gathered positions only skip work: the search costs
  // the same candidates and takes the same moves as the search that bounded every built
  // candidate over its whole order and tested every position (the figures below are that
  // search's, commit df579ff; a bound above the true cost would skip a move and change them).
  struct Case {
    int agents, tasks;
    unsigned seed;
    std::int64_t evaluations;
    int moves;
    double makespan;
  };
  const DubinsCostModel model;
  for (const Case& c : {Case{6, 60, 8, 102'086, 885, 551.83259442969722},
                        Case{3, 12, 4, 11'364, 569, 579.96386175508951},
                        Case{10, 100, 3, 102'021, 377, 508.37576711418882}}) {
    const Problem p = random_problem(c.agents, c.tasks, c.seed);
    LocalSearchOptions options;
    options.max_evaluations = 100'000;
    LocalSearchStats stats;
    const Allocation a = improved_allocate(p, model, {}, options, &stats);
    EXPECT_EQ(stats.evaluations, c.evaluations) << c.tasks;
    EXPECT_EQ(stats.moves, c.moves) << c.tasks;
    EXPECT_NEAR(objective(a).makespan, c.makespan, 1e-9 * c.makespan) << c.tasks;
  }
}

TEST(LowerBound, EachPartBelowTheFleetModelOptimum) {
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Problem p = random_problem(2, 6, seed, 3000);
    const FleetOptimum optimum =
        fleet_optimum(p, model, objective(greedy_allocate(p, model)).makespan, 1'000'000'000);
    ASSERT_TRUE(optimum.proven);
    const LowerBoundParts parts = makespan_lower_bound_parts(p);
    EXPECT_LE(parts.nearest_visit, optimum.makespan) << seed;
    EXPECT_LE(parts.spanning_tree, optimum.makespan) << seed;
    EXPECT_LE(parts.path_forest, optimum.makespan) << seed;
    EXPECT_GE(parts.path_forest, parts.spanning_tree) << seed;  // the best value is kept
  }
}

TEST(LowerBound, PricesTheFirstLegAsTheDubinsPathFromTheAgentsPose) {
  // One point 300 m behind a vehicle: it must turn around first.
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}},
                                 {Task{"t", visit(-300, 0)}});
  const double dubins = sim::dubins_to_point(p.agents[0].pose, sim::Vec2(-300, 0), 150).length;
  EXPECT_NEAR(makespan_lower_bound(p), dubins / 20, 1e-6);
  EXPECT_NEAR(makespan_lower_bound(p, {.turns = false}), 300.0 / 20, 1e-6);
  EXPECT_GT(dubins, 300 + 150);
}

TEST(LowerBound, PathForestKnowsARouteIsAPathNotATree) {
  // One vehicle in the middle of four points 1 km away: the spanning tree is the four
  // spokes (4 km), but a route visits them one after the other: 1 km, then at least three
  // sides of the square (3 x 1.414 km).
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}},
                                 {Task{"e", visit(1000, 0)}, Task{"n", visit(0, 1000)},
                                  Task{"w", visit(-1000, 0)}, Task{"s", visit(0, -1000)}});
  const LowerBoundParts parts = makespan_lower_bound_parts(p, {.turns = false,
                                                               .forest_iterations = 500});
  EXPECT_NEAR(parts.spanning_tree * 20, 4000, 1e-3);
  EXPECT_GT(parts.path_forest * 20, 0.99 * (1000 + 3 * std::sqrt(2.0) * 1000));
  const DubinsCostModel model;
  EXPECT_LE(parts.makespan(), objective(best_allocate(p, model)).makespan);
  EXPECT_EQ(makespan_lower_bound_parts(p, {.forest_iterations = 0}).path_forest, 0);
}

TEST(LowerBound, PathForestGivesEachStartOneRoute) {
  // Two points 1 km either side of vehicle a; vehicle b 100 km away. Merged into one root
  // with two routes, the starts would send a both spokes (2 km); a has one route: 1 km out
  // and 2 km across (b's first leg alone is 100 km).
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150},
                                  Agent{"b", sim::Pose{sim::Vec2(0, 100000), 0}, 20, 150}},
                                 {Task{"e", visit(1000, 0)}, Task{"w", visit(-1000, 0)}});
  const LowerBoundParts parts = makespan_lower_bound_parts(p, {.turns = false,
                                                               .forest_iterations = 500});
  EXPECT_NEAR(parts.spanning_tree * 40, 2000, 1e-3);
  EXPECT_GT(parts.path_forest * 40, 0.99 * 3000);
}

TEST(LowerBound, ZeroWithoutAgentsOrVisitPoints) {
  EXPECT_EQ(makespan_lower_bound(make_problem({}, {Task{"t", visit(1, 1)}})), 0);
  EXPECT_EQ(makespan_lower_bound(
                make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}}, {})),
            0);
}

}  // namespace
}  // namespace csl::ccs
