// The lower bound's benchmarks (sim/ccs/lower_bound.h; docs/CCS.md, "A lower bound"): its
// own cost, the routes' cover, and the bound against the exact optimum of small fleets.
// Linked into csl_bench_ccs with ccs_bench.cpp (its main).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ccs_instances.h"
#include "sim/ccs/cost_model.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/lower_bound.h"
#include "sim/ccs/plan.h"

namespace {

using namespace csl::ccs;
using csl::bench::random_problem;

// The lower bound's own cost (lower_bound.h): the path forest's 100 subgradient steps.
// /T/A/F: F = 1 with the fleet's arrival headings (LowerBoundOptions::fleet_arrivals, for
// DubinsCostModel's plans). Counters: the bound and its turning forest.
void BM_LowerBound(benchmark::State& state) {
  const Problem p = random_problem(static_cast<int>(state.range(1)),
                                   static_cast<int>(state.range(0)), 11);
  const LowerBoundOptions options{.fleet_arrivals = state.range(2) != 0};
  LowerBoundParts parts;
  for (auto _ : state) {
    parts = makespan_lower_bound_parts(p, options);
    benchmark::DoNotOptimize(parts);
  }
  state.counters["bound_s"] = parts.makespan();
  state.counters["bound_turning_s"] = parts.turning_forest;
}
BENCHMARK(BM_LowerBound)
    ->Args({100, 10, 0})->Args({100, 10, 1})->Args({1000, 100, 0})->Args({1000, 100, 1})
    ->Unit(benchmark::kMillisecond);

// The route cover (LowerBoundOptions::route_cover_iterations; docs/CCS.md, "The routes'
// cover"): /T/A/I/S/R/M/H, I subgradient steps on random_problem(A, T) of seed S, R = 1
// with the turns at the points, 0 straight legs (route_cover_turns), M the routes' memory
// (route_cover_memory; 1: none), H = 0 for any plan (the default options), 1 for
// DubinsCostModel's plans (fleet_arrivals) without the turn history, 2 with it
// (route_cover_turn_history; docs/CCS.md, "The turn history"). Its own CPU is the
// benchmark's time (the other parts take ~0.05 s / ~2 s of it). Counters: the cover, the
// bound without it (lower_bound_s) and the bound for DubinsCostModel's plans
// (fleet_bound_s: with fleet_arrivals).
void BM_RouteCover(benchmark::State& state) {
  const Problem p = random_problem(static_cast<int>(state.range(1)),
                                   static_cast<int>(state.range(0)), static_cast<unsigned>(state.range(3)));
  LowerBoundOptions options{.route_cover_iterations = static_cast<int>(state.range(2)),
                            .route_cover_turns = state.range(4) != 0,
                            .route_cover_memory = static_cast<int>(state.range(5))};
  options.fleet_arrivals = state.range(6) > 0;
  options.route_cover_turn_history = state.range(6) > 1 ? 2 : 1;
  LowerBoundParts parts;
  for (auto _ : state) {
    parts = makespan_lower_bound_parts(p, options);
    benchmark::DoNotOptimize(parts);
  }
  state.counters["cover_s"] = parts.route_cover;
  state.counters["lower_bound_s"] = makespan_lower_bound(p);
  state.counters["fleet_bound_s"] = makespan_lower_bound(p, {.fleet_arrivals = true});
}
BENCHMARK(BM_RouteCover)
    ->Args({100, 10, 100, 11, 1, 4, 0})->Args({100, 10, 300, 11, 1, 4, 0})->Args({100, 10, 20, 11, 1, 4, 0})
    ->Args({100, 10, 100, 11, 0, 4, 0})->Args({1000, 100, 100, 11, 1, 4, 0})->Args({1000, 100, 100, 11, 0, 4, 0})
    ->ArgsProduct({{100}, {10}, {100}, {1, 2, 3, 4, 5}, {1}, {4}, {0}})
    ->ArgsProduct({{100}, {10}, {100}, {11}, {0, 1}, {1, 2, 3, 5}, {0}})
    ->ArgsProduct({{100}, {10}, {100}, {1}, {1}, {4}, {1, 2}})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// The cover's LP (LowerBoundOptions::route_cover_lp_steps; docs/CCS.md, "The cover's
// LP"): /T/A/D/S/L, 100 subgradient steps and then L bisection steps of column
// generation on random_problem(A, T) of seed S, with the fleet's arrivals (the bound
// BM_GapDecomposition divides by), D = 0 in the 10 km square, 1 at the paper's density
// (each vehicle 100 km^2 / 3, as BM_GapDecomposition). Its CPU is the benchmark's time.
// Counter: the cover.
void BM_RouteCoverLp(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0)), agents = static_cast<int>(state.range(1));
  const double side = state.range(2) == 0 ? 10000 : 10000 * std::sqrt(agents / 3.0);
  const Problem p = random_problem(agents, tasks, static_cast<unsigned>(state.range(3)), side);
  LowerBoundOptions options{.fleet_arrivals = true, .route_cover_iterations = 100};
  options.route_cover_lp_steps = static_cast<int>(state.range(4));
  LowerBoundParts parts;
  for (auto _ : state) {
    parts = makespan_lower_bound_parts(p, options);
    benchmark::DoNotOptimize(parts);
  }
  state.counters["cover_s"] = parts.route_cover;
}
BENCHMARK(BM_RouteCoverLp)
    ->ArgsProduct({{30}, {3}, {1}, {1}, {0, 7}})->ArgsProduct({{100}, {10}, {1}, {5}, {0, 7}})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// How far the bound BM_GapDecomposition divides by (the more of the fleet bound and the
// routes' cover, with the fleet's arrivals, the turn history and, since 2026-12-17,
// column generation: docs/CCS.md, "The cover's LP") lies below the exact
// fleet-model optimum (fleet_optimum, proven) on small fleets: /A/T/S, A vehicles and T
// visit points in a square of S metres, seeds 1-10 (docs/CCS.md, "The bound against the
// optimum"). About 1 point a km^2 (2 x 7 in 2,650 m, 2 x 9 and 3 x 8 in 3 km) is the
// spacing of the 100 x 10 benchmark's 10 km square; 2 x 9 in 7,750 m that of the paper's
// density (each vehicle 100 km^2 / 3, BM_GapDecomposition's D = 1). Counters: the mean
// and least cover / optimum, the mean fleet bound / optimum, and how many optima were
// proven within the evaluation budget (all of them, or the ratios are not of optima), and
// the mean point-mass optimum (the same points without turns) / the optimum: what the
// turns leave between the two, of which the cover prices the part above it.
constexpr unsigned kOptimumSeeds = 10;

// The fleet-model optimum under `model`, searched from just above the greedy's makespan
// with a budget small instances never reach.
FleetOptimum proven_optimum(const Problem& p, const CostModel& model) {
  return fleet_optimum(p, model, objective(greedy_allocate(p, model)).makespan * (1 + 1e-9),
                       1'000'000'000);
}

void BM_CoverToOptimum(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0)), tasks = static_cast<int>(state.range(1));
  const double side = static_cast<double>(state.range(2));
  const DubinsCostModel model;
  const PointMassCostModel straight;
  const LowerBoundOptions plain{.turns = true, .fleet_arrivals = true};
  LowerBoundOptions cover = plain;
  cover.route_cover_iterations = 100;
  cover.route_cover_lp_steps = 7;
  double mean = 0, least = std::numeric_limits<double>::infinity(), fleet_mean = 0,
         straight_mean = 0;
  int proven = 0;
  for (auto _ : state) {
    mean = fleet_mean = straight_mean = 0;
    least = std::numeric_limits<double>::infinity();
    proven = 0;
    for (unsigned seed = 1; seed <= kOptimumSeeds; ++seed) {
      const Problem p = random_problem(agents, tasks, seed, side);
      const FleetOptimum optimum = proven_optimum(p, model);
      const FleetOptimum straight_optimum = proven_optimum(p, straight);
      proven += optimum.proven && straight_optimum.proven ? 1 : 0;
      const double fleet = makespan_lower_bound(p, plain);
      const double bound = std::max(fleet, makespan_lower_bound_parts(p, cover).route_cover);
      mean += bound / optimum.makespan / kOptimumSeeds;
      least = std::min(least, bound / optimum.makespan);
      fleet_mean += fleet / optimum.makespan / kOptimumSeeds;
      straight_mean += straight_optimum.makespan / optimum.makespan / kOptimumSeeds;
    }
  }
  state.counters["mean_cover_to_optimum"] = mean;
  state.counters["least_cover_to_optimum"] = least;
  state.counters["mean_fleet_to_optimum"] = fleet_mean;
  state.counters["mean_point_mass_optimum_to_optimum"] = straight_mean;
  state.counters["proven"] = proven;
}
BENCHMARK(BM_CoverToOptimum)
    ->Args({2, 7, 10000})->Args({2, 7, 2650})->Args({2, 9, 3000})->Args({3, 8, 3000})
    ->Args({2, 9, 7750})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
