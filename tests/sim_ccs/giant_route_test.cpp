// The giant route construction (sim/ccs/giant_route.h; docs/CCS.md, "A giant route
// construction"): one tour, split into contiguous pieces, at most one per vehicle; a
// complete, deterministic start where it applies, and the improved allocator from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "instances.h"
#include "task_orders_check.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/giant_route.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"

namespace csl::ccs {
namespace {

using testing::expect_every_task_once;
using testing::random_problem;
using testing::visit;
using Construction = LocalSearchOptions::Construction;

// Ten points 200 m apart on the x axis, a vehicle 400 m beyond each end facing the line.
Problem line_between_two_vehicles() {
  std::vector<Task> tasks;
  for (int k = 0; k < 10; ++k) tasks.push_back(Task{testing::numbered('t', k), visit(200.0 * k, 0)});
  std::vector<Agent> agents{Agent{"a1 west", sim::Pose{sim::Vec2(-400, 0), 0}, 20, 150},
                            Agent{"a2 east", sim::Pose{sim::Vec2(2200, 0), M_PI}, 20, 150}};
  return make_problem(std::move(agents), std::move(tasks));
}

TEST(GiantTour, VisitsEveryPointOnce) {
  for (int n : {0, 1, 4, 5, 60}) {
    const Problem p = random_problem(1, n, 3);
    std::vector<sim::Vec2> points;
    for (const Task& t : p.tasks) points.push_back(t.geometry.points.front());
    std::vector<int> tour = giant_tour(points, 150);
    std::sort(tour.begin(), tour.end());
    std::vector<int> every(n);
    std::iota(every.begin(), every.end(), 0);
    EXPECT_EQ(tour, every) << n << " points";
  }
}

TEST(GiantTour, TurnsLessWhenItsCornersArePriced) {
  // Points ~300 m apart, a 150 m turn radius: the priced corners make a tour a little
  // longer and much straighter than the straight-line tour alone.
  const Problem p = random_problem(1, 300, 12, 5000);
  std::vector<sim::Vec2> points;
  for (const Task& t : p.tasks) points.push_back(t.geometry.points.front());
  auto measure = [&](const std::vector<int>& tour) {  // {metres, radians turned}
    double metres = 0, radians = 0;
    const std::size_t n = tour.size();
    for (std::size_t k = 0; k < n; ++k) {
      const sim::Vec2 in = points[tour[k]] - points[tour[(k + n - 1) % n]];
      const sim::Vec2 out = points[tour[(k + 1) % n]] - points[tour[k]];
      metres += out.norm();
      radians += std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
    }
    return std::pair{metres, radians};
  };
  GiantRouteOptions straight;
  straight.turn_weight = 0;
  const auto [straight_metres, straight_radians] = measure(giant_tour(points, 150, straight));
  const auto [metres, radians] = measure(giant_tour(points, 150));
  // Measured: 70.7 km and 321 rad straight, 75.0 km and 236 rad priced.
  EXPECT_LT(radians, 0.8 * straight_radians);
  EXPECT_LT(metres, 1.2 * straight_metres);
}

TEST(GiantRouteSplit, TwoVehiclesAtTheEndsOfALineEachTakeTheNearHalf) {
  const Problem p = line_between_two_vehicles();
  const DubinsCostModel model;
  std::vector<int> path(10);
  std::iota(path.begin(), path.end(), 0);
  const std::optional<RouteSplit> split = split_route(p, model, path);
  ASSERT_TRUE(split);
  EXPECT_EQ(split->orders, (TaskOrders{{0, 1, 2, 3, 4}, {9, 8, 7, 6, 5}}));
  EXPECT_NEAR(split->estimated_makespan, (400 + 4 * 200) / 20.0, 1e-6);
  // The whole construction finds the same tour and split.
  EXPECT_EQ(giant_route_construct(p, model), split->orders);
}

TEST(GiantRouteSplit, LeavesAVehicleWithNothingWhenOneReachesEverythingSooner) {
  // A third vehicle 5 km away would only make the makespan worse: it gets no piece.
  Problem p = line_between_two_vehicles();
  p.agents.push_back(Agent{"far", sim::Pose{sim::Vec2(1000, 5000), 0}, 20, 150});
  const DubinsCostModel model;
  std::vector<int> path(10);
  std::iota(path.begin(), path.end(), 0);
  const std::optional<RouteSplit> split = split_route(p, model, path);
  ASSERT_TRUE(split);
  expect_every_task_once(p, split->orders);
  EXPECT_TRUE(split->orders[2].empty());
}

TEST(GiantRouteConstruction, GivesEveryTaskToExactlyOneVehicleInAtMostOnePiece) {
  const DubinsCostModel model;
  for (const auto& [agents, tasks] : {std::pair{10, 100}, {3, 7}, {7, 3}, {1, 20}, {4, 0}}) {
    const Problem p = random_problem(agents, tasks, 4);
    const std::optional<TaskOrders> orders = giant_route_construct(p, model);
    ASSERT_TRUE(orders) << agents << " x " << tasks;
    expect_every_task_once(p, *orders);
  }
}

TEST(GiantRouteConstruction, IsDeterministic) {
  const DubinsCostModel model;
  const Problem p = random_problem(8, 90, 7);
  EXPECT_EQ(giant_route_construct(p, model), giant_route_construct(p, model));
}

TEST(GiantRouteConstruction, DoesNotApplyWithoutVehiclesOrToATaskThatIsNotAVisitPoint) {
  const DubinsCostModel model;
  Problem p = random_problem(3, 10, 8);
  p.tasks[4].geometry.kind = ir::PrimitiveKind::VisitLine;
  p.tasks[4].geometry.points.push_back(sim::Vec2(0, 0));
  EXPECT_FALSE(giant_route_construct(p, model));
  std::vector<int> path(10);
  std::iota(path.begin(), path.end(), 0);
  EXPECT_FALSE(split_route(p, model, path));
  EXPECT_FALSE(giant_route_construct(Problem{{}, random_problem(1, 5, 8).tasks}, model));
}

TEST(ImprovedAllocateGiantRoute, IsNeverWorseThanItsStart) {
  const DubinsCostModel model;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Problem p = random_problem(10, 100, seed);
    LocalSearchOptions options;
    options.max_evaluations = 30'000;
    options.construction = Construction::GiantRoute;
    const Allocation a = improved_allocate(p, model, {}, options);
    expect_every_task_once(p, task_orders(a));
    const double start =
        objective(cost_orders(p, model, *giant_route_construct(p, model))).makespan;
    EXPECT_LE(objective(a).makespan, start * (1 + kObjectiveEpsilon)) << "seed " << seed;
  }
}

TEST(ImprovedAllocateGiantRoute, BestIsNoWorseThanTheGreedyOrTheGiantRouteStart) {
  const DubinsCostModel model;
  const Problem p = random_problem(10, 100, 5);
  LocalSearchOptions options;
  options.max_evaluations = 0;  // the start alone
  options.construction = Construction::Best;
  const double best = objective(improved_allocate(p, model, {}, options)).makespan;
  EXPECT_LE(best, objective(greedy_allocate(p, model)).makespan * (1 + kObjectiveEpsilon));
  EXPECT_LE(best, objective(cost_orders(p, model, *giant_route_construct(p, model))).makespan *
                      (1 + kObjectiveEpsilon));
}

}  // namespace
}  // namespace csl::ccs
