// The route cover (docs/CCS.md, "A lower bound": the routes' cover; lower_bound_route_cover.cpp):
// the part of the lower bound that sees each vehicle fly one route within the makespan.
// Never above a plan (the properties with the other parts are in
// lower_bound_turns_test.cpp), and above the forests where they miss the balance.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "instances.h"
#include "proven_optimum.h"
#include "sim/ccs/cost_model.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/lower_bound.h"
#include "sim/ccs/lower_bound_route_cover.h"
#include "sim/ccs/lower_bound_turning.h"
#include "sim/geometry/dubins.h"

namespace csl::ccs {
namespace {

using testing::proven_optimum;
using testing::random_problem;
using testing::visit;

constexpr LowerBoundOptions kCover{.route_cover_iterations = 100};

// Six points on a circle of 1 km around vehicle a; vehicle b is 20 km away. The forests
// share the points' 6 km of legs between the two vehicles; a must fly them alone (twice
// the forests' bound: beyond the cover's first ceiling, 1.5 x, so it is raised).
Problem ring_and_a_far_vehicle() {
  std::vector<Task> tasks;
  for (int i = 0; i < 6; ++i) {
    const double angle = std::numbers::pi / 3 * i;
    tasks.push_back(
        Task{testing::numbered('t', i), visit(1000 * std::cos(angle), 1000 * std::sin(angle))});
  }
  return make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150},
                       Agent{"b", sim::Pose{sim::Vec2(20000, 0), 0}, 20, 150}},
                      std::move(tasks));
}

TEST(RouteCover, IsOffByDefaultAndOverTooManyPoints) {
  const Problem p = random_problem(3, 10, 1);
  EXPECT_EQ(makespan_lower_bound_parts(p).route_cover, 0);
  EXPECT_GT(makespan_lower_bound_parts(p, kCover).route_cover, 0);
  const LowerBoundOptions few{.route_cover_iterations = 100, .route_cover_max_points = 9};
  EXPECT_EQ(makespan_lower_bound_parts(p, few).route_cover, 0);
}

TEST(RouteCover, SeesThatAVehicleTooFarAwayCannotShareTheWork) {
  const Problem p = ring_and_a_far_vehicle();
  const LowerBoundParts parts = makespan_lower_bound_parts(p, kCover);
  const FleetOptimum optimum = proven_optimum(p, DubinsCostModel{});
  ASSERT_TRUE(optimum.proven);
  EXPECT_LE(parts.route_cover, optimum.makespan);
  // a flies 1 km out and 5 km around: 300 s at least (the buckets round down a little).
  EXPECT_GE(parts.route_cover, 0.99 * 6000 / 20);
  EXPECT_GT(parts.route_cover, 1.8 * parts.path_forest);
  // Straight lines and first legs (turns = false) bound the point-mass model too.
  const LowerBoundOptions straight_legs{.turns = false, .route_cover_iterations = 100};
  const double straight = makespan_lower_bound_parts(p, straight_legs).route_cover;
  const FleetOptimum point_mass = proven_optimum(p, PointMassCostModel{});
  ASSERT_TRUE(point_mass.proven);
  EXPECT_LE(straight, point_mass.makespan);
  EXPECT_GE(straight, 0.99 * point_mass.makespan);  // tight: a's hexagon is the plan
}

TEST(RouteCover, LeavesOutAPointWithinABucketOfAnotherAndStaysBelowThePlan) {
  // Two tasks at one point, a third 2 km on: the second of the pair costs nothing.
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}},
                                 {Task{"t0", visit(1000, 0)}, Task{"t1", visit(1000, 0)},
                                  Task{"t2", visit(3000, 0)}});
  const double cover = makespan_lower_bound_parts(p, kCover).route_cover;
  EXPECT_LE(cover, objective(best_allocate(p, DubinsCostModel{})).makespan);
  EXPECT_GE(cover, 0.99 * 3000 / 20);
}

// Dense points (30 in a 2 km square against 150 m turns): the turns at the points raise it.
TEST(RouteCover, PricesTheTurnsAtThePointsItPasses) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Problem p = random_problem(3, 30, seed, 2000);
    const double turning = makespan_lower_bound_parts(p, {.route_cover_iterations = 30}).route_cover;
    const double straight =
        makespan_lower_bound_parts(p, {.route_cover_iterations = 30, .route_cover_turns = false})
            .route_cover;
    // 1.1-2.8 % with the routes' memory (2-5 % without it, which the straight legs gain more).
    EXPECT_GT(turning, 1.005 * straight) << seed << " " << turning << " " << straight;
    const DubinsCostModel model;
    EXPECT_GE(objective(improved_allocate(p, model)).makespan, turning) << seed;
  }
}

// Two vehicles, seven points in a 10 km square (legs long against the turns): the cover is
// within 5 % of the fleet-model optimum on each of ten seeds, 2 % on the mean (the turning
// forest: 0.84 of it on the mean). Closer points lose more (3 km: 0.91; docs/CCS.md).
TEST(RouteCover, IsNearTheOptimumOfSmallFleetsWhosePointsAreFarApart) {
  const DubinsCostModel model;
  double mean = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Problem p = random_problem(2, 7, seed, 10000);
    const FleetOptimum optimum = proven_optimum(p, model);
    ASSERT_TRUE(optimum.proven);
    const double ratio = makespan_lower_bound_parts(p, kCover).route_cover / optimum.makespan;
    EXPECT_LE(ratio, 1) << seed;
    EXPECT_GE(ratio, 0.95) << seed;
    mean += ratio / 10;
  }
  EXPECT_GE(mean, 0.98);
}

// The point-mass optimum of a few points by dynamic programming (Held and Karp): for each
// agent and set of points the shortest open path from its start through them, then the
// least over the splits of the points among the agents of the longest path's time.
// O(A 2^n n^2 + A 3^n); n <= 20.
double point_mass_optimum(const Problem& p) {
  const int n = static_cast<int>(p.tasks.size()), sets = 1 << n;
  std::vector<sim::Vec2> at;
  for (const Task& t : p.tasks) at.push_back(t.geometry.points.front());
  std::vector<double> best;  // [set]: the least makespan of the agents so far over it
  std::vector<double> path(static_cast<std::size_t>(sets) * n);  // [set * n + last]: metres
  for (const Agent& agent : p.agents) {
    std::fill(path.begin(), path.end(), std::numeric_limits<double>::infinity());
    for (int j = 0; j < n; ++j) path[(std::size_t{1} << j) * n + j] = (at[j] - agent.pose.position).norm();
    std::vector<double> time(sets, 0.0);  // [set]: this agent's least time through it
    for (int set = 1; set < sets; ++set) {
      double least = std::numeric_limits<double>::infinity();
      for (int j = 0; j < n; ++j) {
        const double here = path[static_cast<std::size_t>(set) * n + j];
        if ((set >> j & 1) == 0 || here == std::numeric_limits<double>::infinity()) continue;
        least = std::min(least, here);
        for (int k = 0; k < n; ++k) {
          if ((set >> k & 1) != 0) continue;
          double& there = path[static_cast<std::size_t>(set | 1 << k) * n + k];
          there = std::min(there, here + (at[k] - at[j]).norm());
        }
      }
      time[set] = least / agent.speed;
    }
    if (best.empty()) {
      best = time;
      continue;
    }
    std::vector<double> joined(sets);
    for (int set = 0; set < sets; ++set) {
      double least = std::numeric_limits<double>::infinity();
      for (int mine = set;; mine = (mine - 1) & set) {  // every subset of set
        least = std::min(least, std::max(time[mine], best[set ^ mine]));
        if (mine == 0) break;
      }
      joined[set] = least;
    }
    best = std::move(joined);
  }
  return best[sets - 1];
}

// 18 points, 3 vehicles, point mass (straight legs): the cover is within 1 % of the
// optimum where a route's memory keeps it from passing points again, and several percent
// below it without (2: only its nearest).
TEST(RouteCover, WithTheRoutesMemoryIsWithinOnePercentOfTheOptimumOfEighteenPoints) {
  const PointMassCostModel model;
  for (const unsigned seed : {1U, 4U}) {
    const Problem p = random_problem(3, 18, seed);
    const double optimum = point_mass_optimum(p);
    ASSERT_LE(optimum, objective(improved_allocate(p, model)).makespan * (1 + 1e-9)) << seed;
    LowerBoundOptions straight{.turns = false, .route_cover_iterations = 100};
    const double cover = makespan_lower_bound_parts(p, straight).route_cover;
    EXPECT_LE(cover, optimum) << seed;
    EXPECT_GE(cover, 0.99 * optimum) << seed;
    straight.route_cover_memory = 2;
    EXPECT_LT(makespan_lower_bound_parts(p, straight).route_cover, 0.97 * optimum) << seed;
  }
}

// 30 points, 3 vehicles, point mass (straight legs): 20 steps on the prizes and then
// column generation over the routes they found (docs/CCS.md, "The cover's LP") reach at
// least what 100 steps alone reach, above the 20 steps alone, and no plan is below it.
TEST(RouteCover, WithColumnGenerationTwentyStepsReachWhatAHundredReachAndNoPlanIsBelow) {
  const PointMassCostModel model;
  for (const unsigned seed : {1U, 2U}) {
    const Problem p = random_problem(3, 30, seed);
    const LowerBoundOptions twenty{.turns = false, .route_cover_iterations = 20};
    LowerBoundOptions hundred = twenty, generated = twenty;
    hundred.route_cover_iterations = 100;
    generated.route_cover_lp_steps = 7;
    const double steps = makespan_lower_bound_parts(p, twenty).route_cover;
    const double more_steps = makespan_lower_bound_parts(p, hundred).route_cover;
    const double lp = makespan_lower_bound_parts(p, generated).route_cover;
    EXPECT_GT(lp, 1.005 * steps) << seed;
    EXPECT_GE(lp, more_steps) << seed;
    EXPECT_LE(lp, objective(improved_allocate(p, model)).makespan) << seed;
  }
}

// `count` vehicles anywhere in a square of `side` metres, each its own heading, speed and
// turn radius drawn from the ranges (m/s, metres).
std::vector<Agent> random_agents(std::mt19937& rng, int count, double side, std::pair<double, double> speed,
                                 std::pair<double, double> radius) {
  std::uniform_real_distribution<double> coord(0, side), unit(0, 1);
  std::vector<Agent> agents;
  for (int i = 0; i < count; ++i) {
    const sim::Vec2 at(coord(rng), coord(rng));
    const double heading = 6.3 * unit(rng);
    const double v = speed.first + (speed.second - speed.first) * unit(rng);
    const double r = radius.first + (radius.second - radius.first) * unit(rng);
    agents.push_back(Agent{testing::numbered('a', i), {at, heading}, v, r});
  }
  return agents;
}

// Random fleets of 1-3 vehicles (own speeds of 10-30 m/s) and 2-11 points in a square of
// 300 m to 10 km, some points in clusters of 2-4 within 5 % of the side (where a route
// could pass points again within a few legs): the cover with straight legs and the
// routes' memory (4 and 6, and 4 with column generation after 2 steps, so that it prices
// tables: after 20 the routes found already reach 1 on such few points) is never above
// the point-mass optimum.
RC_GTEST_PROP(RouteCover, WithTheRoutesMemoryNeverAboveThePointMassOptimumOfRandomFleets, ()) {
  const int agents = *rc::gen::inRange(1, 4);
  const int tasks = *rc::gen::inRange(2, 12);
  const double side = *rc::gen::inRange(300, 10001);
  std::mt19937 rng(*rc::gen::arbitrary<unsigned>());
  std::uniform_real_distribution<double> coord(0, side), unit(0, 1);
  std::vector<Agent> as = random_agents(rng, agents, side, {10, 30}, {150, 150});
  std::vector<Task> ts;
  while (static_cast<int>(ts.size()) < tasks) {
    const sim::Vec2 centre(coord(rng), coord(rng));
    const int cluster = std::min(tasks - static_cast<int>(ts.size()), 1 + static_cast<int>(4 * unit(rng)));
    for (int i = 0; i < cluster; ++i) {
      const sim::Vec2 at = centre + 0.05 * side * sim::Vec2(unit(rng), unit(rng));
      ts.push_back(Task{testing::numbered('t', static_cast<int>(ts.size())), visit(at.x(), at.y())});
    }
  }
  const Problem p = make_problem(std::move(as), std::move(ts));
  const double optimum = point_mass_optimum(p);
  for (const int memory : {4, 6}) {
    const LowerBoundOptions straight{.turns = false, .route_cover_iterations = 20, .route_cover_memory = memory};
    RC_ASSERT(makespan_lower_bound_parts(p, straight).route_cover <= optimum * (1 + 1e-9));
  }
  const LowerBoundOptions generated{.turns = false, .route_cover_iterations = 2, .route_cover_lp_steps = 7};
  RC_ASSERT(makespan_lower_bound_parts(p, generated).route_cover <= optimum * (1 + 1e-9));
}

// With the fleet's arrivals (plans DubinsCostModel flies) each turn is priced by the
// headings the leg before can arrive with: never above the fleet-model optimum of 1-2
// vehicles (their own turn radii of 50-250 m) and 3-8 points in a square of 1-10 km, where
// most legs are longer than two radii (the cover is near the optimum there); with
// column generation too (after 2 steps, so that it prices tables).
RC_GTEST_PROP(RouteCover, WithTheFleetsArrivalsNeverAboveTheFleetModelOptimum, ()) {
  const int agents = *rc::gen::inRange(1, 3);
  const int tasks = *rc::gen::inRange(3, 9);
  const double side = *rc::gen::inRange(1000, 10001);
  std::mt19937 rng(*rc::gen::arbitrary<unsigned>());
  std::uniform_real_distribution<double> coord(0, side);
  std::vector<Agent> as = random_agents(rng, agents, side, {20, 20}, {50, 250});
  std::vector<Task> ts;
  for (int i = 0; i < tasks; ++i) ts.push_back(Task{testing::numbered('t', i), visit(coord(rng), coord(rng))});
  const Problem p = make_problem(std::move(as), std::move(ts));
  const FleetOptimum optimum = proven_optimum(p, DubinsCostModel{});
  RC_ASSERT(optimum.proven);
  const LowerBoundOptions fleet{.fleet_arrivals = true, .route_cover_iterations = 30};
  RC_ASSERT(makespan_lower_bound_parts(p, fleet).route_cover <= optimum.makespan);
  const LowerBoundOptions generated{.fleet_arrivals = true, .route_cover_iterations = 2, .route_cover_lp_steps = 7};
  RC_ASSERT(makespan_lower_bound_parts(p, generated).route_cover <= optimum.makespan);
}

// The turn history's bins (lower_bound_route_cover.h), against flown legs: a vehicle of
// a radius in the fleet's range leaves k with any heading and flies to l, then on to l', as
// DubinsCostModel flies (the shortest path with free final heading); the bin it arrives
// in at l is among reachable_bins, and the one at l' among arrival_bins of those.
TEST(RouteCover, TheTurnHistorysBinsHoldEveryHeadingTwoLegsInARowArriveWith) {
  constexpr int kBins = 64;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  auto bin = [](double heading) {
    const double h = heading - kTwoPi * std::floor(heading / kTwoPi);
    return std::min(kBins - 1, static_cast<int>(h / (kTwoPi / kBins)));
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  std::array<unsigned char, kBins> leaving{}, allowed{};
  std::array<std::int16_t, kBins> first{}, count{};
  std::array<unsigned char, kBins> one_leg{};
  int narrower = 0;  // cases where the history keeps fewer bins than the last leg alone
  constexpr int kCases = 5000;
  for (int i = 0; i < kCases; ++i) {
    const double least = 50 + 200 * unit(rng), largest = least * (1 + 0.5 * unit(rng) * unit(rng));
    const double radius = least + (largest - least) * unit(rng);
    const sim::Vec2 k(3000 * unit(rng), 3000 * unit(rng));
    const double first_chord = kTwoPi * unit(rng), second_chord = kTwoPi * unit(rng);
    const sim::Vec2 l = k + (100 + 3000 * unit(rng) * unit(rng)) * sim::Vec2(std::cos(first_chord), std::sin(first_chord));
    const sim::Vec2 next = l + (100 + 3000 * unit(rng) * unit(rng)) * sim::Vec2(std::cos(second_chord), std::sin(second_chord));
    const sim::PointPath to_l = sim::dubins_to_point(sim::Pose{k, kTwoPi * unit(rng)}, l, radius);
    const sim::PointPath on = sim::dubins_to_point(to_l.end, next, radius);
    lower_bound_internal::reachable_bins(k, l, largest, kBins, leaving.data());
    ASSERT_TRUE(leaving[bin(to_l.end.heading)]) << i;
    lower_bound_internal::limit_arrivals(l, next, least, largest, kBins, first.data(), count.data());
    lower_bound_internal::arrival_bins(l, next, leaving.data(), first.data(), count.data(), largest, kBins,
                                       allowed.data());
    ASSERT_TRUE(allowed[bin(on.end.heading)]) << i;
    lower_bound_internal::reachable_bins(l, next, largest, kBins, one_leg.data());
    narrower += std::count(allowed.begin(), allowed.end(), 1) < std::count(one_leg.begin(), one_leg.end(), 1);
  }
  EXPECT_GT(narrower, kCases / 4);
}

// 4-7 points along a random walk (legs of 0.3-3 km, turns of up to 120 degrees either way)
// and 1-2 vehicles of their own turn radii (50-250 m): routes that follow the walk fly two
// legs to turning nearest in a row, where the turn history prices the next turn over the
// headings the second leg arrives with from those the first arrives with. Never above the
// fleet-model optimum.
RC_GTEST_PROP(RouteCover, WithTheTurnHistoryNeverAboveTheFleetModelOptimumOfWalks, ()) {
  const int agents = *rc::gen::inRange(1, 3);
  const int tasks = *rc::gen::inRange(4, 8);
  std::mt19937 rng(*rc::gen::arbitrary<unsigned>());
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Agent> as = random_agents(rng, agents, 3000, {20, 20}, {50, 250});
  std::vector<Task> ts;
  sim::Vec2 at(1500, 1500);
  double heading = 2 * std::numbers::pi * unit(rng);
  for (int i = 0; i < tasks; ++i) {
    heading += (2 * unit(rng) - 1) * 2 * std::numbers::pi / 3;
    at += (300 + 2700 * unit(rng)) * sim::Vec2(std::cos(heading), std::sin(heading));
    ts.push_back(Task{testing::numbered('t', i), visit(at.x(), at.y())});
  }
  const Problem p = make_problem(std::move(as), std::move(ts));
  const FleetOptimum optimum = proven_optimum(p, DubinsCostModel{});
  RC_ASSERT(optimum.proven);
  // 500 buckets (a quarter of the default: metres rounded down more coarsely) keep the
  // cases quick.
  const LowerBoundOptions history{.fleet_arrivals = true, .route_cover_iterations = 30,
                                  .route_cover_buckets = 500};
  RC_ASSERT(makespan_lower_bound_parts(p, history).route_cover <= optimum.makespan);
}

// A random walk of seven legs of 0.5-1.5 km turning up to 90 degrees either way: the turn
// history closes 52 % of the cover's gap to the flown optimum (295.5 s; the cover 282.2 s
// without it, 289.1 s with it; before the first two points' turns were flown, 279.9 s and
// 286.7 s, 44 %) and stays below it.
TEST(RouteCover, WithTheTurnHistoryPricesMoreOfTheTurnsOfAWalk) {
  std::vector<Task> walk;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double x = 0, y = 0, heading = 0;
  for (int i = 0; i < 7; ++i) {
    heading += std::numbers::pi / 2 * u(rng);
    const double leg = 1000 * (1 + 0.5 * u(rng));
    x += leg * std::cos(heading);
    y += leg * std::sin(heading);
    walk.push_back(Task{testing::numbered('t', i), visit(x, y)});
  }
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}}, std::move(walk));
  const FleetOptimum optimum = proven_optimum(p, DubinsCostModel{});
  ASSERT_TRUE(optimum.proven);
  LowerBoundOptions without{.fleet_arrivals = true, .route_cover_iterations = 30};
  without.route_cover_turn_history = 1;
  const LowerBoundOptions with{.fleet_arrivals = true, .route_cover_iterations = 30};
  const double before = makespan_lower_bound_parts(p, without).route_cover;
  const double after = makespan_lower_bound_parts(p, with).route_cover;
  EXPECT_LE(after, optimum.makespan);
  EXPECT_GT(after, before + 0.4 * (optimum.makespan - before));
}

// A staircase of 2 km legs with a quarter turn at every step: flown as DubinsCostModel
// flies it, each leg arrives along its chord, so the vehicle turns a quarter turn after
// it; with the fleet's arrivals the cover prices those turns whole where each leg
// leaves, where the bisector halves see only what turning partly before the point saves.
TEST(RouteCover, WithTheFleetsArrivalsPricesTheQuarterTurnsOfAStaircase) {
  std::vector<Task> steps;
  for (int i = 1; i <= 6; ++i) {
    steps.push_back(Task{testing::numbered('t', i - 1), visit(2000.0 * ((i + 1) / 2), 2000.0 * (i / 2))});
  }
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}}, std::move(steps));
  const FleetOptimum optimum = proven_optimum(p, DubinsCostModel{});
  ASSERT_TRUE(optimum.proven);
  const double halves = makespan_lower_bound_parts(p, {.route_cover_iterations = 30}).route_cover;
  const double arrivals =
      makespan_lower_bound_parts(p, {.fleet_arrivals = true, .route_cover_iterations = 30}).route_cover;
  // 12 km of straight legs take 600 s; the turns: 3.1 s by the halves, 20.4 s with the
  // arrivals (12.1 s with the turns at the first two points priced by the table, 18.1 s
  // with the second's), 25.8 s flown.
  constexpr double kStraight = 12000.0 / 20;
  EXPECT_LE(arrivals, optimum.makespan);
  EXPECT_GT(arrivals - kStraight, 3 * (halves - kStraight));
}

// One vehicle at the origin heading east (20 m/s, 150 m radius) visiting `points`, whose
// optimum turns for at least `turns` seconds beyond `straight` metres of legs: the cover
// with the fleet's arrivals is that optimum, up to its buckets' rounding.
void expect_the_cover_is_the_flown_optimum(std::vector<Task> points, double straight, double turns) {
  const Problem p =
      make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}}, std::move(points));
  const FleetOptimum optimum = proven_optimum(p, DubinsCostModel{});
  ASSERT_TRUE(optimum.proven);
  const double cover =
      makespan_lower_bound_parts(p, {.fleet_arrivals = true, .route_cover_iterations = 30}).route_cover;
  EXPECT_GT(optimum.makespan, straight / 20 + turns);
  EXPECT_LE(cover, optimum.makespan);
  EXPECT_GE(cover, optimum.makespan * 0.995);
}

// With the fleet's arrivals the heading a vehicle reaches its first point with is known
// (its first leg is DubinsCostModel's shortest path with free final heading), so the turn
// there is priced (FirstTurns): a vehicle heading east flies 3 km to its first point ahead
// and turns back to the second, 3 km behind where it started (the other way round it would
// turn back twice); before, that turn was free and the cover was the straight legs' time
// (449.7 s, the optimum 471.6 s).
TEST(RouteCover, WithTheFleetsArrivalsPricesTheTurnAtTheFirstPoint) {
  expect_the_cover_is_the_flown_optimum({Task{"t0", visit(3000, 0)}, Task{"t1", visit(-3000, 0)}},
                                        9000, 10);
}

// And the turn at the second point: from there the leg to the third is flown too. A
// vehicle heading east flies 3 km to its first point, turns left for 400 m to the second
// (a leg short enough that the heading it arrives with could lie within 49 degrees either
// side of its chord) and right again for 3 km to the third (337.7 s; with the second
// point's turn priced by the table, the cover was 326.9 s).
TEST(RouteCover, WithTheFleetsArrivalsPricesTheTurnsAtTheFirstTwoPoints) {
  expect_the_cover_is_the_flown_optimum(
      {Task{"t0", visit(3000, 0)}, Task{"t1", visit(3000, 400)}, Task{"t2", visit(6000, 400)}},
      6400, 10);
}

// The benchmark's 100 x 10 (seeds 1-2, 20 steps): over 2 % above the forests with the
// fleet's arrivals, and no plan below it.
TEST(RouteCover, RaisesTheBoundAtOneHundredPointsAndNoPlanIsBelowIt) {
  const DubinsCostModel model;
  LocalSearchOptions quick;
  quick.max_evaluations = 20'000;
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const Problem p = random_problem(10, 100, seed);
    const LowerBoundParts parts = makespan_lower_bound_parts(p, {.route_cover_iterations = 20});
    const double others = std::max(
        {parts.path_forest, parts.turning_forest, makespan_lower_bound(p, {.fleet_arrivals = true})});
    EXPECT_GT(parts.route_cover, 1.02 * others) << seed;
    EXPECT_GE(objective(greedy_allocate(p, model)).makespan, parts.route_cover) << seed;
    EXPECT_GE(objective(improved_allocate(p, model, {}, quick)).makespan, parts.route_cover) << seed;
  }
}

}  // namespace
}  // namespace csl::ccs
