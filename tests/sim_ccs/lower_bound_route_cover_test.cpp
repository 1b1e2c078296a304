// The route cover (docs/CCS.md, "A lower bound": the routes' cover; lower_bound_route_cover.cpp):
// the part of the lower bound that sees each vehicle fly one route within the makespan.
// Never above a plan (the properties with the other parts are in
// lower_bound_turns_test.cpp), and above the forests where they miss the balance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "instances.h"
#include "proven_optimum.h"
#include "sim/ccs/cost_model.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/lower_bound.h"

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
    EXPECT_GT(turning, 1.02 * straight) << seed << " " << turning << " " << straight;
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
