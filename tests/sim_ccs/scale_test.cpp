// The improved allocator and the lower bound at scale (docs/CCS.md, "A lower bound at
// scale", "A time budget"): what every allocation must satisfy whatever stopped the
// search, the time budget, determinism, and the bound's parts.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "instances.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/local_search_prepared_model.h"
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
  options.construction = LocalSearchOptions::Construction::Greedy;  // the start it returns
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
    options.only_changed_plans = false;  // the search of those figures: every move scanned,
    options.early_exit = false;          // every candidate that passes the bounds costed in full,
    options.construction = LocalSearchOptions::Construction::Greedy;  // from the greedy,
    options.tie_break = LocalSearchOptions::TieBreak::TotalCost;      // ties by the total cost,
    options.kick = LocalSearchOptions::Kick::Moves;                    // runs of steps moved
    LocalSearchStats stats;
    const Allocation a = improved_allocate(p, model, {}, options, &stats);
    EXPECT_EQ(stats.evaluations, c.evaluations) << c.tasks;
    EXPECT_EQ(stats.moves, c.moves) << c.tasks;
    EXPECT_NEAR(objective(a).makespan, c.makespan, 1e-9 * c.makespan) << c.tasks;
  }
}

TEST(LocalSearchAtScale, ItsSkipsOfWholePlansAndPlanPairsTakeTheSameMovesAsTheSearchBefore) {
  // With the defaults (changed plans only, the longest plans' tie-break, ruin and recreate
  // at the paper's density), a pass skips an inactive plan with no near task in an active
  // plan, gathers a segment's positions only in the plans it is scanned with, and skips a
  // pair of plans whose tails cannot be exchanged for the better (each only skips
  // candidates the O(1) bounds reject one by one): the search costs and takes the same as
  // before those skips (the figures below are that search's, commit 7a1c2e7).
  struct Case {
    int agents, tasks;
    unsigned seed;
    double side;
    std::int64_t evaluations;
    int moves;
    double makespan;
  };
  const DubinsCostModel model;
  for (const Case& c : {Case{30, 300, 4, 10000 * std::sqrt(10.0), 200'424, 1577, 773.67797807810018},
                        Case{30, 300, 4, 10000, 204'823, 1121, 307.61971512341069},
                        Case{100, 1000, 2, 10000 * std::sqrt(100 / 3.0), 200'787, 1669, 806.81396017015754}}) {
    const Problem p = random_problem(c.agents, c.tasks, c.seed, c.side);
    LocalSearchOptions options;
    options.max_evaluations = 200'000;  // deterministic: no clock
    options.kicks = 1000;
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

sim::TaskGeometry line(std::vector<sim::Vec2> points) {
  sim::TaskGeometry g;
  g.kind = ir::PrimitiveKind::VisitLine;
  g.points = std::move(points);
  return g;
}

sim::TaskGeometry sweep(double x, double y, double w, double h, double angle) {
  sim::TaskGeometry g;
  g.kind = ir::PrimitiveKind::SweepArea;
  const sim::Vec2 u(std::cos(angle), std::sin(angle)), v(-std::sin(angle), std::cos(angle));
  const sim::Vec2 o(x, y);
  g.points = {o, o + w * u, o + w * u + h * v, o + h * v};
  return g;
}

// Small instances of visit points, visit lines and sweeps (2 of each kind, lines 300 m to
// 1 km, sweeps up to 500 m x 400 m at the default 100 m lanes) in a 3 km square.
Problem mixed_problem(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0, 3000), unit(0, 1);
  auto at = [&] { return sim::Vec2(coord(rng), coord(rng)); };
  std::vector<Agent> as;
  for (int i = 0; i < 2; ++i) as.push_back(Agent{testing::numbered('a', i), {at(), 6.28 * unit(rng)}, 20, 150});
  std::vector<Task> ts;
  for (int i = 0; i < 2; ++i) {
    const sim::Vec2 p = at();
    ts.push_back(Task{testing::numbered('p', i), visit(p.x(), p.y())});
    const sim::Vec2 a = at();
    const double angle = 6.28 * unit(rng), length = 300 + 700 * unit(rng);
    ts.push_back(Task{testing::numbered('l', i),
                      line({a, a + length * sim::Vec2(std::cos(angle), std::sin(angle))})});
    const sim::Vec2 c = at();
    ts.push_back(Task{testing::numbered('s', i),
                      sweep(c.x(), c.y(), 200 + 300 * unit(rng), 150 + 250 * unit(rng),
                            6.28 * unit(rng))});
  }
  return make_problem(std::move(as), std::move(ts));
}

TEST(LowerBound, EachPartBelowTheFleetModelOptimumWithLinesAndSweeps) {
  const DubinsCostModel dubins;
  const PointMassCostModel point_mass;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Problem p = mixed_problem(seed);
    for (const bool turns : {true, false}) {
      // turns: the Dubins model's bound; straight lines: a bound of both models.
      // (With the route cover, of the visit points alone: lower_bound_route_cover_test.cpp.)
      const LowerBoundParts parts =
          makespan_lower_bound_parts(p, {.turns = turns, .route_cover_iterations = 50});
      EXPECT_GT(parts.route_cover, 0) << seed;
      EXPECT_GT(parts.total_work, 0) << seed;
      EXPECT_GE(parts.spanning_tree, parts.total_work) << seed;
      EXPECT_GE(parts.path_forest, parts.spanning_tree) << seed;
      for (const CostModel* model : {static_cast<const CostModel*>(&dubins),
                                     static_cast<const CostModel*>(&point_mass)}) {
        if (turns && model == &point_mass) continue;
        const FleetOptimum optimum = fleet_optimum(
            p, *model, objective(greedy_allocate(p, *model)).makespan * (1 + 1e-9), 1'000'000'000);
        ASSERT_TRUE(optimum.proven);
        EXPECT_LE(parts.nearest_visit, optimum.makespan) << seed << turns;
        EXPECT_LE(parts.spanning_tree, optimum.makespan) << seed << turns;
        EXPECT_LE(parts.path_forest, optimum.makespan) << seed << turns;
        EXPECT_LE(parts.turning_forest, optimum.makespan) << seed << turns;
        EXPECT_LE(parts.route_cover, optimum.makespan) << seed << turns;
      }
    }
  }
}

TEST(LowerBound, CountsALinesExecutionAndEntersItWithItsHeading) {
  // A 1 km line pointing back at the vehicle: it turns around to enter it at its far end,
  // then flies it: exactly what the nearest visit prices.
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}},
                                 {Task{"l", line({sim::Vec2(1000, 0), sim::Vec2(0, 0)})}});
  const double flown = DubinsCostModel{}.append(p.agents[0], p.agents[0].pose,
                                                p.tasks[0].geometry).cost;
  EXPECT_GT(flown, 2000 + 150);
  const LowerBoundParts parts = makespan_lower_bound_parts(p);
  EXPECT_NEAR(parts.nearest_visit, flown / 20, 1e-6);
  EXPECT_NEAR(parts.total_work, 1000.0 / 20, 1e-6);
  EXPECT_NEAR(makespan_lower_bound(p, {.turns = false}), 2000.0 / 20, 1e-6);
}

TEST(LowerBound, PricesASweepAsItsCheapestWayFromTheVehicle) {
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(-500, 300), 1}, 20, 150}},
                                 {Task{"s", sweep(0, 0, 800, 600, 0.3)}});
  const double flown = DubinsCostModel{}.append(p.agents[0], p.agents[0].pose,
                                                p.tasks[0].geometry).cost;
  EXPECT_NEAR(makespan_lower_bound(p), flown / 20, 1e-6 * flown);
  // Straight lines: at least the lanes (6 of 800 m) or the area over the lane width.
  EXPECT_GE(makespan_lower_bound(p, {.turns = false}) * 20, 800.0 * 600 / 100 * (1 - 1e-9));
}

TEST(LowerBound, EntersATaskAtOneEndAndLeavesItAtTheOther) {
  // Line 1 starts at the vehicle and ends at x = 1 km, line 2 ends there too and starts
  // at x = 2 km. A route flies 1, then 1 km back out to 2's start, then 2: 3 km. Were a
  // line's two ends alike, a tree would join the two lines' common end: 2 km.
  const Problem p = make_problem(
      {Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}},
      {Task{"l1", line({sim::Vec2(0, 0), sim::Vec2(1000, 0)})},
       Task{"l2", line({sim::Vec2(2000, 0), sim::Vec2(1000, 0)})}});
  const LowerBoundParts parts = makespan_lower_bound_parts(p, {.turns = false});
  EXPECT_NEAR(parts.spanning_tree * 20, 3000, 1e-3);
  EXPECT_NEAR(parts.total_work * 20, 2000, 1e-3);
  const PointMassCostModel point_mass;
  const FleetOptimum optimum = fleet_optimum(p, point_mass, 1e9, 1'000'000);
  ASSERT_TRUE(optimum.proven);
  EXPECT_NEAR(parts.makespan(), optimum.makespan, 1e-6);  // tight
}

TEST(LowerBound, IsTheOptimumWhenEachVehicleHasItsOwnLongLine) {
  // Four vehicles, each at the start of a 5 km line along its heading: 250 s is what
  // the best plan flies and what the bound gives (nearest visit and total work alike).
  std::vector<Agent> agents;
  std::vector<Task> tasks;
  for (int i = 0; i < 4; ++i) {
    const sim::Vec2 start(0, 3000.0 * i);
    agents.push_back(Agent{testing::numbered('a', i), sim::Pose{start, 0}, 20, 150});
    tasks.push_back(Task{testing::numbered('l', i), line({start, start + sim::Vec2(5000, 0)})});
  }
  const Problem p = make_problem(std::move(agents), std::move(tasks));
  const DubinsCostModel model;
  EXPECT_NEAR(objective(best_allocate(p, model)).makespan, 250, 1e-6);
  EXPECT_NEAR(makespan_lower_bound(p), 250, 1e-6);
  EXPECT_NEAR(makespan_lower_bound_parts(p).total_work, 4 * 5000.0 / 80, 1e-6);  // = 250 s
}

TEST(TravelCostLowerBound, NeverAboveWhatTheDubinsModelPricesForLinesAndSweeps) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-3000, 3000), unit(0, 1);
  const DubinsCostModel model;
  int close = 0;
  for (int k = 0; k < 400; ++k) {
    sim::TaskGeometry g;
    const double shape = unit(rng);
    if (shape < 0.25) {
      g = line({sim::Vec2(coord(rng), coord(rng)), sim::Vec2(coord(rng), coord(rng)),
                sim::Vec2(coord(rng), coord(rng))});
    } else if (shape < 0.75) {
      g = sweep(coord(rng) / 3, coord(rng) / 3, 100 + 1000 * unit(rng), 50 + 800 * unit(rng),
                6.28 * unit(rng));
    } else {  // an L (concave) or a triangle
      g.kind = ir::PrimitiveKind::SweepArea;
      const double w = 300 + 700 * unit(rng);
      g.points = shape < 0.9 ? std::vector<sim::Vec2>{{0, 0}, {w, 0}, {w, 200}, {200, 200}, {200, w}, {0, w}}
                             : std::vector<sim::Vec2>{{0, 0}, {w, 100}, {w / 3, w}};
    }
    if (unit(rng) < 0.5) g.width = 30 + 400 * unit(rng);
    const Agent agent{"a", sim::Pose{sim::Vec2(coord(rng), coord(rng)), 6.28 * unit(rng)}, 20,
                      unit(rng) < 0.5 ? 150.0 : 40.0};
    const double bound = model.lower_bound(agent, agent.pose, g);
    const double cost = model.append(agent, agent.pose, g).cost;
    EXPECT_LE(bound, cost) << k;
    EXPECT_GT(bound, 0) << k;
    close += bound > 0.6 * cost;
  }
  EXPECT_GT(close, 200);  // and not far below it
}

TEST(LowerBound, PricesTheLegOntoALinesHeadingAsACurvatureBoundedPath) {
  // A point 1 km ahead, and a line starting 100 m to its left that runs back: from the
  // point the vehicle must turn around to enter it, far more than the 100 m straight.
  const Problem p = make_problem(
      {Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}},
      {Task{"p", visit(1000, 0)}, Task{"l", line({sim::Vec2(1000, 100), sim::Vec2(0, 100)})}});
  const LowerBoundParts turning = makespan_lower_bound_parts(p);
  const LowerBoundParts straight = makespan_lower_bound_parts(p, {.turning_legs_within = 0});
  EXPECT_NEAR(straight.spanning_tree * 20, 1000 + 100 + 1000, 1e-3);
  EXPECT_GT(turning.spanning_tree * 20, 2100 + 150);
  const DubinsCostModel model;
  const FleetOptimum optimum = fleet_optimum(p, model, 1e9, 1'000'000);
  ASSERT_TRUE(optimum.proven);
  EXPECT_LE(turning.makespan(), optimum.makespan);
}

TEST(TravelTaskEnds, BoundAStepAfterAStepUnderEitherModel) {
  // What the local search's step bound assumes: after u, appending v costs at least the
  // straight line from one of u's exits to one of v's entries plus v's execution.
  const DubinsCostModel dubins;
  const PointMassCostModel point_mass;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const Problem p = mixed_problem(seed);
    const Agent& agent = p.agents[0];
    for (const Task& u : p.tasks) {
      for (const Task& v : p.tasks) {
        const TravelTaskEnds from = travel_task_ends(u.geometry);
        const TravelTaskEnds to = travel_task_ends(v.geometry);
        double least = std::numeric_limits<double>::infinity();
        for (const sim::Vec2& e : from.exits) {
          for (const sim::Vec2& g : to.entries) least = std::min(least, (g - e).norm());
        }
        for (const CostModel* model : {static_cast<const CostModel*>(&dubins),
                                       static_cast<const CostModel*>(&point_mass)}) {
          const StepCost first = model->append(agent, agent.pose, u.geometry);
          const StepCost next = model->append(agent, first.end, v.geometry);
          EXPECT_LE(least + to.execution, next.cost * (1 + 1e-9)) << seed << u.id << v.id;
        }
      }
    }
  }
}

TEST(LocalSearchAtScale, SearchesLinesAndSweepsToAFlyableAllocationAboveTheBound) {
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Problem p = mixed_problem(seed);
    LocalSearchOptions options;
    options.max_evaluations = 20'000;
    const Allocation a = improved_allocate(p, model, {}, options);
    const double greedy = objective(greedy_allocate(p, model)).makespan;
    EXPECT_LE(objective(a).makespan, greedy);
    EXPECT_GE(objective(a).makespan, makespan_lower_bound(p));
    // Each step costs what the model prices after the previous one.
    for (std::size_t i = 0; i < a.plans.size(); ++i) {
      sim::Pose at = p.agents[i].pose;
      for (const PlanStep& step : a.plans[i].steps) {
        const StepCost c = model.append(p.agents[i], at, p.tasks[step.task].geometry);
        EXPECT_NEAR(step.cost, c.cost, 1e-6 * c.cost);
        at = c.end;
      }
    }
  }
}

TEST(PreparedTravelModel, PricesEveryTaskAsTheDubinsModelToTheLastBit) {
  const DubinsCostModel dubins;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-500, 3500), unit(0, 1);
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Problem p = mixed_problem(seed);
    p.agents[1].turn_radius = 60;  // two radii
    const PreparedTravelModel prepared(p, dubins);
    ASSERT_TRUE(prepared.active());
    for (const Agent& agent : p.agents) {
      for (const Task& t : p.tasks) {
        for (int k = 0; k < 20; ++k) {
          const sim::Pose from{sim::Vec2(coord(rng), coord(rng)), 6.28 * unit(rng)};
          const StepCost want = dubins.append(agent, from, t.geometry);
          const StepCost got = prepared.append(agent, from, t.geometry);
          EXPECT_EQ(got.cost, want.cost) << t.id;
          EXPECT_EQ(got.end.position, want.end.position) << t.id;
          EXPECT_EQ(got.end.heading, want.end.heading) << t.id;
        }
      }
    }
  }
  // Not a Dubins model: nothing prepared.
  EXPECT_FALSE(PreparedTravelModel(mixed_problem(1), PointMassCostModel{}).active());
}

TEST(LowerBound, ZeroWithoutAgentsOrVisitPoints) {
  EXPECT_EQ(makespan_lower_bound(make_problem({}, {Task{"t", visit(1, 1)}})), 0);
  EXPECT_EQ(makespan_lower_bound(
                make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}}, {})),
            0);
}

}  // namespace
}  // namespace csl::ccs
