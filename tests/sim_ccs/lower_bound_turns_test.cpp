// The turn-aware part of the lower bound (docs/CCS.md, "A lower bound": the turning
// forest; sim/ccs/turn_excess.h): the excess at a visit point on hand-made geometry, never
// above what a curvature-bounded path flies, and the bound never above any plan.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "instances.h"
#include "proven_optimum.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/lower_bound.h"
#include "sim/ccs/turn_excess.h"
#include "sim/geometry/dubins.h"

namespace csl::ccs {
namespace {

using testing::proven_optimum;
using testing::random_problem;
using testing::visit;

constexpr double kPi = std::numbers::pi;

TEST(LineReachExcess, IsZeroHeadingAlongTheNormalAndAQuarterTurnsLossAcross) {
  EXPECT_EQ(line_reach_excess(0, 500, 150), 0);
  // A quarter turn climbs r: r pi / 2 flown for r of the distance.
  EXPECT_NEAR(line_reach_excess(kPi / 2, 500, 150), 150 * (kPi / 2 - 1), 1e-9);
  // Heading away: a half turn gains nothing.
  EXPECT_NEAR(line_reach_excess(kPi, 500, 150), 150 * kPi, 1e-9);
  // A line reached during the quarter turn: at 1 - cos psi = h / r... psi = acos(1 - h/r).
  EXPECT_NEAR(line_reach_excess(kPi / 2, 75, 150), 150 * (kPi / 2 - std::asin(0.5)) - 75, 1e-9);
}

TEST(LineReachExcess, NeverAboveTheShortestPathToAPointOfTheLineAndReachesIt) {
  // From (0, 0), the line y = h; heading phi off +y. The least Dubins path to a point of
  // the line (sampled every metre) is at least h + X, and the turn's own end point is at X.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0, kPi), distance(1, 600);
  for (int i = 0; i < 200; ++i) {
    const double phi = angle(rng), h = distance(rng), r = 150;
    const sim::Pose from{sim::Vec2(0, 0), kPi / 2 - phi};  // phi clockwise of +y
    double least = std::numeric_limits<double>::infinity();
    for (double x = -1200; x <= 1200; x += 1) {
      least = std::min(least, sim::dubins_to_point(from, sim::Vec2(x, h), r).length);
    }
    const double bound = h + line_reach_excess(phi, h, r);
    EXPECT_LE(bound, least + 1e-6) << phi << " " << h;
    EXPECT_GE(bound, least - 2) << phi << " " << h;  // the sampling's 1 m, turned
  }
}

TEST(TurnExcess, IsZeroThroughCollinearPointsAndAboutRPiLess2ForAUTurn) {
  EXPECT_EQ(turn_excess_lower_bound(sim::Vec2(-500, 0), sim::Vec2(0, 0), sim::Vec2(700, 0), 150, 64), 0);
  // Out 1 km and back (b next to a): the heading at j is at best across, each leg's half
  // next to j turns a quarter: 2 r (pi / 2 - 1); the bins give a little less.
  const double u_turn =
      turn_excess_lower_bound(sim::Vec2(-1000, 0), sim::Vec2(0, 0), sim::Vec2(-1000, 1), 150, 64);
  EXPECT_LE(u_turn, 150 * (kPi - 2) + 1e-9);
  EXPECT_GE(u_turn, 0.9 * 150 * (kPi - 2));  // 64 bins of 5.6 degrees
  // More bins, never less.
  EXPECT_GE(turn_excess_lower_bound(sim::Vec2(-1000, 0), sim::Vec2(0, 0), sim::Vec2(-1000, 1), 150, 256),
            u_turn);
}

TEST(TurnExcess, NeverAboveTwoLegsFlownThroughThePointWithOneHeading) {
  // The least over the heading at j (sampled finely) of the shortest paths from a (any
  // heading) to j and from j to b (any heading), less the straight lines.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-800, 800);
  for (int i = 0; i < 300; ++i) {
    const sim::Vec2 a(coord(rng), coord(rng)), b(coord(rng), coord(rng)), j(0, 0);
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3600; ++k) {
      const double theta = 2 * kPi * k / 3600;
      // a -> (j, theta) with a free start heading: backwards from (j, theta + pi) to a.
      const double in = sim::dubins_to_point(sim::Pose{j, theta + kPi}, a, 150).length;
      const double out = sim::dubins_to_point(sim::Pose{j, theta}, b, 150).length;
      least = std::min(least, in + out);
    }
    const double excess = least - a.norm() - b.norm();
    EXPECT_LE(turn_excess_lower_bound(a, j, b, 150, 64), excess + 1e-6) << i;
  }
}

// Points dense against the turn radius (1.5 km square, 150 m radius), where turns matter.
TEST(LowerBound, TurningForestBelowTheFleetModelOptimumAndAboveThePathForest) {
  const DubinsCostModel model;
  double gained = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const Problem p = random_problem(2, 6, seed, 1500);
    const FleetOptimum optimum = proven_optimum(p, model);
    ASSERT_TRUE(optimum.proven);
    const LowerBoundParts parts = makespan_lower_bound_parts(p, {.forest_iterations = 300});
    EXPECT_GT(parts.turning_forest, 0) << seed;
    EXPECT_LE(parts.turning_forest, optimum.makespan) << seed;
    EXPECT_LE(parts.makespan(), optimum.makespan) << seed;
    EXPECT_LE(makespan_lower_bound(p, {.forest_iterations = 300, .fleet_arrivals = true}), optimum.makespan)
        << seed;
    gained += parts.turning_forest / parts.path_forest / 8;
  }
  EXPECT_GT(gained, 1.0);  // on average it sees something the path forest does not
  const Problem p = random_problem(2, 6, 1, 1500);
  EXPECT_EQ(makespan_lower_bound_parts(p, {.turn_headings = 0}).turning_forest, 0);
  EXPECT_EQ(makespan_lower_bound_parts(p, {.turns = false}).turning_forest, 0);
  EXPECT_EQ(makespan_lower_bound_parts(p, {.turning_forest_max_nodes = 5}).turning_forest, 0);
}

TEST(LowerBound, TurningForestBelowTheFleetModelOptimumWithPointsCloserThanTwoRadii) {
  // 7 points in 500 m: most legs shorter than 2 r, where a leg's halves reach the bisector
  // within their turn.
  const DubinsCostModel model;
  for (unsigned seed = 11; seed <= 16; ++seed) {
    const Problem p = random_problem(2, 7, seed, 500);
    const FleetOptimum optimum = proven_optimum(p, model);
    ASSERT_TRUE(optimum.proven);
    EXPECT_LE(makespan_lower_bound_parts(p).turning_forest, optimum.makespan) << seed;
    EXPECT_LE(makespan_lower_bound(p, {.fleet_arrivals = true}), optimum.makespan) << seed;
  }
}

TEST(LowerBound, TurningForestBelowTheFleetModelOptimumWithALine) {
  // Points and a visit line: a point's leg to the line's entry or from its exit is priced
  // whole, the point's end of it at lambda's least.
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(0, 1500), unit(0, 1);
    std::vector<Agent> as;
    for (int i = 0; i < 2; ++i) {
      as.push_back(Agent{testing::numbered('a', i), {sim::Vec2(coord(rng), coord(rng)), 6.28 * unit(rng)}, 20, 150});
    }
    std::vector<Task> ts;
    for (int i = 0; i < 5; ++i) ts.push_back(Task{testing::numbered('p', i), visit(coord(rng), coord(rng))});
    sim::TaskGeometry line;
    line.kind = ir::PrimitiveKind::VisitLine;
    const sim::Vec2 from(coord(rng), coord(rng));
    line.points = {from, from + sim::Vec2(400, 300)};
    ts.push_back(Task{"line", line});
    const Problem p = make_problem(std::move(as), std::move(ts));
    const FleetOptimum optimum = proven_optimum(p, model);
    ASSERT_TRUE(optimum.proven);
    const LowerBoundParts parts = makespan_lower_bound_parts(p);
    EXPECT_GT(parts.turning_forest, 0) << seed;
    EXPECT_LE(parts.turning_forest, optimum.makespan) << seed;
    EXPECT_LE(makespan_lower_bound(p, {.fleet_arrivals = true}), optimum.makespan) << seed;
  }
}

// A random small fleet for the properties below (drawn with rapidcheck's generators: 1-3
// vehicles, each its own pose, speed of 10-30 m/s and turn radius of 50-250 m; 1-6 points
// in a square of side drawn from [min_side, max_side] metres).
Problem random_small_fleet(int min_side, int max_side) {
  const int agents = *rc::gen::inRange(1, 4);
  const int tasks = *rc::gen::inRange(1, 7);
  const double side = *rc::gen::inRange(min_side, max_side + 1);
  std::mt19937 rng(*rc::gen::arbitrary<unsigned>());
  std::uniform_real_distribution<double> coord(0, side), unit(0, 1);
  std::vector<Agent> as;
  for (int i = 0; i < agents; ++i) {
    as.push_back(Agent{testing::numbered('a', i), {sim::Vec2(coord(rng), coord(rng)), 6.3 * unit(rng)},
                       10 + 20 * unit(rng), 50 + 200 * unit(rng)});
  }
  std::vector<Task> ts;
  for (int i = 0; i < tasks; ++i) ts.push_back(Task{testing::numbered('t', i), visit(coord(rng), coord(rng))});
  return make_problem(std::move(as), std::move(ts));
}

// The bound, with and without the fleet's arrival headings (the optimum is
// DubinsCostModel's), and its route cover are never above the fleet-model optimum.
void check_below_the_fleet_model_optimum(const Problem& p) {
  const FleetOptimum optimum = proven_optimum(p, DubinsCostModel{});
  RC_ASSERT(optimum.proven);
  const LowerBoundParts parts = makespan_lower_bound_parts(p);
  RC_ASSERT(parts.turning_forest <= optimum.makespan);
  RC_ASSERT(parts.makespan() <= optimum.makespan);
  const LowerBoundParts fleet = makespan_lower_bound_parts(p, {.fleet_arrivals = true});
  RC_ASSERT(fleet.turning_forest <= optimum.makespan);
  RC_ASSERT(fleet.makespan() <= optimum.makespan);
  // The route cover (lower_bound_route_cover_test.cpp), also with the fleet's arrivals.
  RC_ASSERT(makespan_lower_bound_parts(p, {.route_cover_iterations = 50}).route_cover <= optimum.makespan);
  RC_ASSERT(makespan_lower_bound_parts(p, {.fleet_arrivals = true, .route_cover_iterations = 50}).route_cover <=
            optimum.makespan);
}

// Points in a 200 m to 5 km square.
RC_GTEST_PROP(LowerBound, NeverAboveTheFleetModelOptimumOfRandomSmallFleets, ()) {
  check_below_the_fleet_model_optimum(random_small_fleet(200, 5000));
}

// Dense: points in a 100 m to 600 m square, so most legs are shorter than two radii,
// where the arrival is limited per departure bin.
RC_GTEST_PROP(LowerBound, NeverAboveTheFleetModelOptimumOfRandomDenseSmallFleets, ()) {
  check_below_the_fleet_model_optimum(random_small_fleet(100, 600));
}

TEST(LowerBound, TurningForestKnowsAVehicleMustTurnBackThroughTwoPoints) {
  // One vehicle, two points on either side of it 400 m away: out to one, turn back through
  // the start, to the other. The straight legs are 400 + 800 m; the turn at the first point
  // costs at least r (pi - 2) = 171 m less the bins' rounding (64 bins: 157 m).
  const Problem p = make_problem({Agent{"a", sim::Pose{sim::Vec2(0, 0), 0}, 20, 150}},
                                 {Task{"e", visit(400, 0)}, Task{"w", visit(-400, 0)}});
  const LowerBoundParts parts = makespan_lower_bound_parts(p, {.forest_iterations = 300});
  EXPECT_GT(parts.turning_forest * 20, 1200 + 0.9 * 150 * (kPi - 2));
  EXPECT_LE(parts.makespan(), objective(best_allocate(p, DubinsCostModel{})).makespan);
}

TEST(LowerBound, NoPlanOfAnyAllocatorBelowTheTurningBound) {
  const DubinsCostModel model;
  LocalSearchOptions quick;
  quick.max_evaluations = 20'000;
  const LowerBoundOptions fleet{.fleet_arrivals = true};
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Problem p = random_problem(10, 100, seed);
    const double bound = std::max(makespan_lower_bound(p), makespan_lower_bound(p, fleet));
    EXPECT_GE(objective(greedy_allocate(p, model)).makespan, bound) << seed;
    EXPECT_GE(objective(improved_allocate(p, model, {}, quick)).makespan, bound) << seed;
  }
  // The benchmark's 1,000 x 100 (BM_ImprovedScale, seed 11: ~2.5 s of CPU for the bound,
  // ~6 s with the fleet's arrivals).
  {
    const Problem p = random_problem(100, 1000, 11);
    const LowerBoundParts parts = makespan_lower_bound_parts(p);
    const LowerBoundParts with_arrivals = makespan_lower_bound_parts(p, fleet);
    EXPECT_GT(parts.turning_forest, parts.path_forest);
    EXPECT_GT(with_arrivals.turning_forest, parts.turning_forest);
    const double bound = std::max(parts.makespan(), with_arrivals.makespan());
    EXPECT_GE(objective(greedy_allocate(p, model)).makespan, bound);
    EXPECT_GE(objective(improved_allocate(p, model, {}, quick)).makespan, bound);
  }
  // Denser: 30 points in a 2 km square.
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Problem p = random_problem(3, 30, seed, 2000);
    const LowerBoundParts parts = makespan_lower_bound_parts(p);
    EXPECT_GT(parts.turning_forest, parts.path_forest) << seed;
    const double bound = std::max(parts.makespan(), makespan_lower_bound(p, fleet));
    EXPECT_GE(objective(improved_allocate(p, model, {}, quick)).makespan, bound) << seed;
  }
}

// With DubinsCostModel's arrival headings the turning forest sees more of the turns: at
// 100 x 10 (legs mostly longer than 2 turn radii) over 1 % more.
TEST(LowerBound, FleetArrivalsRaiseTheTurningForestAtOneHundredPoints) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Problem p = random_problem(10, 100, seed);
    const double plain = makespan_lower_bound_parts(p).turning_forest;
    EXPECT_GT(makespan_lower_bound_parts(p, {.fleet_arrivals = true}).turning_forest, 1.01 * plain) << seed;
    // The first legs' arrivals alone.
    EXPECT_GT(makespan_lower_bound_parts(p, {.fleet_arrivals = true, .fleet_arrival_neighbours = 0})
                  .turning_forest, plain) << seed;
  }
}

}  // namespace
}  // namespace csl::ccs
