// CCS allocation benchmarks (docs/CCS.md, "Complexity"): the incremental greedy on
// 1,000 tasks x 100 vehicles (target < 100 ms), with Dubins and point-mass costs; the
// exact solvers on 10 tasks x 3 vehicles; re-planning; the distributed protocol, also at
// fleet scale (100 to 1,000 vehicles x 100 tasks); the improved allocator at scale. The
// lower bound's own benchmarks: ccs_bound_bench.cpp (the same executable); the instances:
// ccs_instances.h.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <map>
#include <optional>

#include "sim/ccs/construction.h"
#include "sim/ccs/distributed.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/exact.h"
#include "sim/ccs/exact_dubins.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/giant_route.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/lower_bound.h"
#include "sim/ccs/plan_consensus.h"
#include "sim/ccs/replan.h"
#include "ccs_instances.h"
#include "mixed_workload.h"

namespace {

using namespace csl::ccs;
using csl::bench::random_problem;

void BM_GreedyDubins(benchmark::State& state) {
  const Problem p = random_problem(static_cast<int>(state.range(1)), static_cast<int>(state.range(0)), 1);
  const DubinsCostModel model;
  for (auto _ : state) benchmark::DoNotOptimize(greedy_allocate(p, model));
}
BENCHMARK(BM_GreedyDubins)->Args({1000, 100})->Args({100, 10})->Unit(benchmark::kMillisecond);

void BM_GreedyPointMass(benchmark::State& state) {
  const Problem p = random_problem(static_cast<int>(state.range(1)), static_cast<int>(state.range(0)), 1);
  const PointMassCostModel model;
  for (auto _ : state) benchmark::DoNotOptimize(greedy_allocate(p, model));
}
BENCHMARK(BM_GreedyPointMass)->Args({1000, 100})->Unit(benchmark::kMillisecond);

void BM_ReplanDubins(benchmark::State& state) {
  const Problem p = random_problem(100, 1000, 1);
  const DubinsCostModel model;
  const TaskOrders orders = task_orders(greedy_allocate(p, model));
  const std::vector<bool> started(100, true);
  for (auto _ : state) benchmark::DoNotOptimize(replan(p, model, orders, started));
}
BENCHMARK(BM_ReplanDubins)->Unit(benchmark::kMillisecond);

void BM_ExactPointMass(benchmark::State& state) {
  const Problem p = random_problem(3, 10, 2);
  for (auto _ : state) benchmark::DoNotOptimize(exact_point_mass(p));
}
BENCHMARK(BM_ExactPointMass)->Unit(benchmark::kMillisecond);

void BM_ExactDubins(benchmark::State& state) {
  const Problem p = random_problem(3, 10, 2);
  for (auto _ : state) benchmark::DoNotOptimize(exact_dubins(p, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_ExactDubins)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

// The protocol of a benchmark argument: 0 the paper's greedy consensus, 1 plan consensus.
ProtocolOptions protocol(int kind) {
  ProtocolOptions o;
  o.timeout_margin_seconds = 60;
  o.allocator = kind == 0 ? AllocatorKind::Greedy : AllocatorKind::Improved;
  return o;
}

void BM_DistributedLoss30(benchmark::State& state) {
  const Problem p = random_problem(5, 50, 3);
  TaskBook book;
  for (const Task& t : p.tasks) book[t.id] = t.geometry;
  const DubinsCostModel model;
  int rounds = 0;
  for (auto _ : state) {
    DistributedCcs run(book, model, p.agents, protocol(static_cast<int>(state.range(0))),
                       NetworkOptions{1, 0, 0.3, 0.25, 7});
    run.run_until_converged(10000);
    rounds = run.round();
  }
  state.counters["rounds"] = rounds;
}
BENCHMARK(BM_DistributedLoss30)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The distributed protocol at fleet scale: N vehicles x 100 tasks, no loss, from the
// first round until every agent agrees, then 100 more rounds. Second argument: 0 the
// paper's greedy consensus, 1 plan consensus. Counters: the rounds it took to agree; the
// CPU time of one round of the whole simulation (every vehicle's agent, and every
// delivery, in this process) averaged over those rounds (round_ms), and of a round once
// agreed (steady_round_ms: what the fleet costs while nothing changes); the CPU time to
// agree (converge_ms). Memory:
//   /usr/bin/time -v build/bench/sim/csl_bench_ccs --benchmark_filter=BM_DistributedFleet/1000/1
void BM_DistributedFleet(benchmark::State& state) {
  const int vehicles = static_cast<int>(state.range(0));
  const Problem p = random_problem(vehicles, 100, 4);
  TaskBook book;
  for (const Task& t : p.tasks) book[t.id] = t.geometry;
  const DubinsCostModel model;
  int rounds = 0;
  double converge = 0, steady = 0;
  for (auto _ : state) {
    DistributedCcs run(book, model, p.agents, protocol(static_cast<int>(state.range(1))),
                       NetworkOptions{1, 0, 0, 0.25, 7});
    std::clock_t start = std::clock();
    run.run_until_converged(10000);
    converge += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    rounds = run.round();
    start = std::clock();
    for (int i = 0; i < 100; ++i) run.run_round();
    steady += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / 100;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rounds"] = rounds;
  state.counters["converge_ms"] = 1e3 * converge / n;
  state.counters["round_ms"] = 1e3 * converge / n / rounds;
  state.counters["steady_round_ms"] = 1e3 * steady / n;
  state.counters["vehicle_round_ms"] = 1e3 * converge / n / rounds / vehicles;
}
BENCHMARK(BM_DistributedFleet)
    ->Args({100, 0})->Args({100, 1})->Args({200, 0})->Args({200, 1})->Args({1000, 0})
    ->Args({1000, 1})->Unit(benchmark::kMillisecond)->Iterations(1);

// The improved allocator at scale (issue 15, item 3): T tasks x A vehicles, Dubins, the
// third argument its time budget in ms (0: best_allocate's defaults, a budget of 2,000,000
// evaluations and no time budget; else LocalSearchOptions::time_budget_seconds with the
// evaluations and kicks unbounded: the anytime search), the fourth 1 to count it in CPU
// time (time_budget_cpu: what the search can do with that much of a core, whatever the
// machine's load), 0 in wall-clock time. Counters: its makespan against the
// lower bound (lower_bound.h, every part) and against the spanning tree with straight lines
// alone (the bound before the path forest), the greedy's, and what stopped the search.
void BM_ImprovedScale(benchmark::State& state) {
  const Problem p = random_problem(static_cast<int>(state.range(1)),
                                   static_cast<int>(state.range(0)), 11);
  const DubinsCostModel model;
  LocalSearchOptions options;
  if (state.range(2) > 0) {
    options.time_budget_seconds = static_cast<double>(state.range(2)) / 1000;
    options.max_evaluations = std::int64_t{1} << 60;
    options.kicks = 1'000'000'000;
    options.time_budget_cpu = state.range(3) != 0;
  }
  double makespan = 0, mean_metres = 0;
  LocalSearchStats stats;
  for (auto _ : state) {
    stats = {};
    const Allocation a = state.range(2) > 0 ? improved_allocate(p, model, {}, options, &stats)
                                            : best_allocate(p, model);
    makespan = objective(a).makespan;
    mean_metres = objective(a).total_cost / static_cast<double>(p.agents.size());
    benchmark::DoNotOptimize(makespan);
  }
  const LowerBoundParts parts = makespan_lower_bound_parts(p);
  const double bound = parts.makespan();
  state.counters["makespan_s"] = makespan;
  state.counters["mean_plan_s"] = mean_metres / p.agents.front().speed;
  state.counters["lower_bound_s"] = bound;
  state.counters["bound_visit_s"] = parts.nearest_visit;
  state.counters["bound_tree_s"] = parts.spanning_tree;
  state.counters["bound_forest_s"] = parts.path_forest;
  state.counters["bound_turning_s"] = parts.turning_forest;
  state.counters["to_bound"] = makespan / bound;
  state.counters["to_tree_bound"] =
      makespan / makespan_lower_bound(p, {.turns = false, .forest_iterations = 0});
  state.counters["greedy_to_bound"] = objective(greedy_allocate(p, model)).makespan / bound;
  state.counters["kicks_improved"] = stats.kicks_improved;
  state.counters["evaluations"] = static_cast<double>(stats.evaluations);
}
BENCHMARK(BM_ImprovedScale)
    ->Args({100, 10, 0, 0})->Args({1000, 100, 0, 0})
    ->Args({100, 10, 50, 0})->Args({100, 10, 50, 1})->Args({100, 10, 1000, 1})
    ->Args({1000, 100, 1000, 0})->Args({1000, 100, 1000, 1})
    ->Unit(benchmark::kMillisecond);
// The same searches run long (Iterations(1); 100 x 10: 30 s, 1000 x 100: 60 s of CPU): the
// best plans found, to tell how much of the gap to the bound the allocator could still
// close (scripts/alloc-scale.sh runs it).
BENCHMARK(BM_ImprovedScale)
    ->Name("BM_LongSearchReference")
    ->Args({100, 10, 30'000, 1})->Args({1000, 100, 60'000, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// The improved allocator with `options` on seeds 1-5 of random_problem(A, T) (T, A: the
// benchmark's first two arguments); the bounds are computed before the timed loop.
// Counters: the mean makespan, the mean and worst makespan / lower bound, and the same
// against the bound with the fleet's arrival headings (fleet_arrivals: the plans are
// DubinsCostModel's; the more of the two bounds).
// With cover_iterations > 0, also against the more of that bound and the route cover of
// that many steps (mean_to_cover_bound, worst_to_cover_bound).
// The seeds the allocation benchmarks average over, and their mean and worst ratio.
constexpr unsigned kSeeds = 5;
struct Ratios {
  double mean = 0, worst = 0;
  void add(double r) { mean += r / kSeeds, worst = std::max(worst, r); }
};

void improve_over_seeds(benchmark::State& state, const LocalSearchOptions& options,
                        int cover_iterations = 0) {
  std::vector<Problem> problems;
  std::vector<double> bounds, fleet_bounds, cover_bounds;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    problems.push_back(random_problem(static_cast<int>(state.range(1)),
                                      static_cast<int>(state.range(0)), seed));
    bounds.push_back(makespan_lower_bound(problems.back()));
    fleet_bounds.push_back(
        std::max(bounds.back(), makespan_lower_bound(problems.back(), {.fleet_arrivals = true})));
    cover_bounds.push_back(std::max(
        fleet_bounds.back(),
        cover_iterations > 0
            ? makespan_lower_bound_parts(problems.back(), {.route_cover_iterations = cover_iterations})
                  .route_cover
            : 0.0));
  }
  double makespan = 0;
  Ratios to_bound, to_fleet, to_cover;
  for (auto _ : state) {
    makespan = 0;
    to_bound = to_fleet = to_cover = {};
    for (unsigned i = 0; i < kSeeds; ++i) {
      const double m =
          objective(improved_allocate(problems[i], DubinsCostModel{}, {}, options)).makespan;
      makespan += m / kSeeds;
      to_bound.add(m / bounds[i]);
      to_fleet.add(m / fleet_bounds[i]);
      to_cover.add(m / cover_bounds[i]);
    }
  }
  state.counters["mean_makespan_s"] = makespan;
  state.counters["mean_to_bound"] = to_bound.mean;
  state.counters["worst_to_bound"] = to_bound.worst;
  state.counters["mean_to_fleet_bound"] = to_fleet.mean;
  state.counters["worst_to_fleet_bound"] = to_fleet.worst;
  if (cover_iterations > 0) {
    state.counters["mean_to_cover_bound"] = to_cover.mean;
    state.counters["worst_to_cover_bound"] = to_cover.worst;
  }
}

// The anytime search's options: `ms` milliseconds of CPU, evaluations and kicks unbounded
// (0: the defaults, best_allocate's evaluation budget, no clock).
void cpu_budget(LocalSearchOptions& options, std::int64_t ms) {
  if (ms <= 0) return;
  options.time_budget_seconds = static_cast<double>(ms) / 1000;
  options.max_evaluations = std::int64_t{1} << 60;
  options.kicks = 1'000'000'000;
  options.time_budget_cpu = true;
}

// The anytime search over seeds 1-5 of the same instances (docs/CCS.md, "The improved
// allocator at scale"; one instance says little: which kick pays off is luck):
// /T/A/MS/V, MS milliseconds of CPU per instance; V = 0 the search before its two savings
// (only_changed_plans and early_exit off), 1 the defaults, 2 the defaults with the
// ruin-and-recreate kick. Counters: the mean and worst makespan / lower bound.
void BM_ImprovedSeeds(benchmark::State& state) {
  LocalSearchOptions options;
  cpu_budget(options, state.range(2));
  options.only_changed_plans = options.early_exit = state.range(3) != 0;
  if (state.range(3) == 2) options.kick = LocalSearchOptions::Kick::RuinRecreate;
  improve_over_seeds(state, options);
}
BENCHMARK(BM_ImprovedSeeds)
    ->Args({100, 10, 50, 0})->Args({100, 10, 50, 1})->Args({100, 10, 50, 2})
    ->Args({1000, 100, 1000, 0})->Args({1000, 100, 1000, 1})->Args({1000, 100, 1000, 2})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// The defaults (BM_ImprovedSeeds/T/A/MS/1) against the route cover too (100 steps, before
// the timed loop: ~25 s at 100 x 10, ~7 minutes at 1,000 x 100): /T/A/MS.
void BM_ImprovedSeedsCover(benchmark::State& state) {
  LocalSearchOptions options;
  cpu_budget(options, state.range(2));
  improve_over_seeds(state, options, 100);
}
BENCHMARK(BM_ImprovedSeedsCover)->Args({100, 10, 50})->Args({100, 10, 1000})->Args({1000, 100, 1000})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// Where the gap to the route cover lies (docs/CCS.md, "Where the gap lies"): /T/A/MS/D/M,
// the defaults with MS milliseconds of CPU on seeds 1-5, in the 10 km square (D = 0) or
// at the paper's density (D = 1: each vehicle the paper's 100 km^2 / 3, a square of
// 10 km x sqrt(A / 3)), flown by DubinsCostModel (M = 0; bound: the fleet bound and the
// cover, 100 steps and, since 2026-12-17, column generation: docs/CCS.md, "The cover's
// LP") or by PointMassCostModel (M = 1: no turns; bound: the straight-line bound and
// cover; the ratios do not depend on the square's size, since every length scales with
// it). /T/A/MS/D/M/O: O = 0 the defaults, 1 the defaults before the ninth
// round (docs/CCS.md, "Idle vehicles": the greedy's start and the total cost's tie-break).
// Counters: the mean and worst makespan / that bound, and what divides it into the work
// and the balance (docs/CCS.md, "The work and the balance"): the plans' mean time / that
// bound and the shortest plan / that bound (means over the seeds). All rows: several
// hours, most of it the covers at 1,000 x 100 and the 30 s searches.
void BM_GapDecomposition(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0)), agents = static_cast<int>(state.range(1));
  const double side = state.range(3) == 0 ? 10000 : 10000 * std::sqrt(agents / 3.0);
  const bool point_mass = state.range(4) != 0;
  const DubinsCostModel dubins;
  const PointMassCostModel straight;
  const CostModel& model = point_mass ? static_cast<const CostModel&>(straight) : dubins;
  LocalSearchOptions options;
  cpu_budget(options, state.range(2));
  if (state.range(5) == 1) {
    options.construction = LocalSearchOptions::Construction::Greedy;
    options.tie_break = LocalSearchOptions::TieBreak::TotalCost;
  }
  std::vector<Problem> problems;
  std::vector<double> bounds;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    problems.push_back(random_problem(agents, tasks, seed, side));
    const LowerBoundOptions plain{.turns = !point_mass, .fleet_arrivals = !point_mass};
    LowerBoundOptions cover = plain;
    cover.route_cover_iterations = 100;
    cover.route_cover_lp_steps = 7;
    bounds.push_back(std::max(makespan_lower_bound(problems.back(), plain),
                              makespan_lower_bound_parts(problems.back(), cover).route_cover));
  }
  Ratios to_cover, plans_to_cover, shortest_to_cover;
  for (auto _ : state) {
    to_cover = plans_to_cover = shortest_to_cover = {};
    for (unsigned i = 0; i < kSeeds; ++i) {
      const Allocation allocation = improved_allocate(problems[i], model, {}, options);
      to_cover.add(objective(allocation).makespan / bounds[i]);
      double sum = 0, shortest = std::numeric_limits<double>::infinity();
      for (const AgentPlan& plan : allocation.plans) {
        sum += plan.completion_time();
        shortest = std::min(shortest, plan.completion_time());
      }
      plans_to_cover.add(sum / static_cast<double>(allocation.plans.size()) / bounds[i]);
      shortest_to_cover.add(shortest / bounds[i]);
    }
  }
  state.counters["mean_to_cover_bound"] = to_cover.mean;
  state.counters["worst_to_cover_bound"] = to_cover.worst;
  // The work and the balance: makespan / bound = (the plans' mean time / bound) x
  // (makespan / the plans' mean time). Both means over the seeds.
  state.counters["plans_mean_to_cover_bound"] = plans_to_cover.mean;
  state.counters["shortest_plan_to_cover_bound"] = shortest_to_cover.mean;
}
BENCHMARK(BM_GapDecomposition)
    ->Args({100, 10, 50, 0, 0, 0})->Args({100, 10, 50, 1, 0, 0})->Args({100, 10, 50, 0, 1, 0})
    ->Args({100, 10, 1000, 0, 1, 0})->Args({30, 3, 50, 1, 0, 0})->Args({30, 3, 50, 0, 1, 0})
    ->Args({1000, 100, 1000, 1, 0, 0})->Args({1000, 100, 1000, 0, 1, 0})
    ->Args({100, 10, 30'000, 0, 1, 0})->Args({1000, 100, 30'000, 0, 1, 0})
    ->Args({100, 10, 50, 1, 0, 1})->Args({100, 10, 50, 0, 1, 1})
    ->Args({1000, 100, 1000, 1, 0, 1})->Args({1000, 100, 1000, 0, 1, 1})
    ->Args({100, 10, 1000, 1, 0, 0})->Args({100, 10, 30'000, 1, 0, 0})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// The start of a benchmark argument (LocalSearchOptions::construction): 0 the greedy, 1
// the partition, 2 the better of both, 3 the giant route, 4 the best of all three.
LocalSearchOptions::Construction construction_of(std::int64_t c) {
  using Construction = LocalSearchOptions::Construction;
  switch (c) {
    case 1: return Construction::Partition;
    case 2: return Construction::Better;
    case 3: return Construction::GiantRoute;
    case 4: return Construction::Best;
    default: return Construction::Greedy;
  }
}

// The starts of the search (LocalSearchOptions::construction; docs/CCS.md, "A partition
// construction", "A giant route construction"): /T/A/MS/C, C as construction_of, with MS
// milliseconds of CPU (0: best_allocate's evaluation budget, no clock). Counters: the
// start's makespan (start_s: the construction alone) and the search's.
void BM_ConstructionScale(benchmark::State& state) {
  const Problem p = random_problem(static_cast<int>(state.range(1)),
                                   static_cast<int>(state.range(0)), 11);
  const DubinsCostModel model;
  LocalSearchOptions options;
  options.construction = construction_of(state.range(3));
  cpu_budget(options, state.range(2));
  LocalSearchOptions start_only = options;
  start_only.max_evaluations = 0;
  start_only.time_budget_seconds = 0;
  double makespan = 0, start = 0;
  LocalSearchStats stats;
  for (auto _ : state) {
    stats = {};
    makespan = objective(improved_allocate(p, model, {}, options, &stats)).makespan;
    benchmark::DoNotOptimize(makespan);
  }
  start = objective(improved_allocate(p, model, {}, start_only)).makespan;
  const double bound = makespan_lower_bound(p);
  state.counters["start_s"] = start;
  state.counters["makespan_s"] = makespan;
  state.counters["to_bound"] = makespan / bound;
  state.counters["evaluations"] = static_cast<double>(stats.evaluations);
}
BENCHMARK(BM_ConstructionScale)
    ->Args({100, 10, 50, 0})->Args({100, 10, 50, 1})->Args({100, 10, 50, 2})
    ->Args({100, 10, 0, 0})->Args({100, 10, 0, 2})
    ->Args({1000, 100, 1000, 0})->Args({1000, 100, 1000, 1})->Args({1000, 100, 1000, 2})
    ->Args({1000, 100, 0, 0})->Args({1000, 100, 0, 2})
    ->Args({100, 10, 50, 3})->Args({100, 10, 50, 4})->Args({100, 10, 0, 3})
    ->Args({1000, 100, 1000, 3})->Args({1000, 100, 1000, 4})->Args({1000, 100, 0, 3})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// The same comparison over seeds 1-5: /T/A/C/MS, C as construction_of, MS milliseconds of
// CPU per instance (0: the deterministic evaluation budget, so the plans do not depend on
// the machine). Counters: the mean makespan and its ratio to the bound.
void BM_ConstructionSeeds(benchmark::State& state) {
  LocalSearchOptions options;
  options.construction = construction_of(state.range(2));
  cpu_budget(options, state.range(3));
  improve_over_seeds(state, options);
}
BENCHMARK(BM_ConstructionSeeds)
    ->Args({100, 10, 0, 0})->Args({100, 10, 1, 0})->Args({100, 10, 2, 0})
    ->Args({1000, 100, 0, 0})->Args({1000, 100, 1, 0})->Args({1000, 100, 2, 0})
    ->Args({100, 10, 3, 0})->Args({1000, 100, 3, 0})
    ->Args({100, 10, 0, 50})->Args({100, 10, 3, 50})->Args({100, 10, 4, 50})
    ->Args({1000, 100, 0, 1000})->Args({1000, 100, 3, 1000})->Args({1000, 100, 4, 1000})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// A construction alone, against the greedy on the same instance (seed 11): its CPU, and
// the start's makespan (counters).
template <typename Construct>
void construction_alone(benchmark::State& state, Construct construct) {
  const Problem p = random_problem(static_cast<int>(state.range(1)),
                                   static_cast<int>(state.range(0)), 11);
  const DubinsCostModel model;
  std::int64_t evaluations = 0;
  std::optional<TaskOrders> orders;
  for (auto _ : state) {
    evaluations = 0;
    orders = construct(p, model, &evaluations);
    benchmark::DoNotOptimize(orders);
  }
  state.counters["start_s"] = objective(cost_orders(p, model, *orders)).makespan;
  state.counters["greedy_s"] = objective(greedy_allocate(p, model)).makespan;
  state.counters["evaluations"] = static_cast<double>(evaluations);
}

// The partition construction (construction.h).
void BM_PartitionConstruct(benchmark::State& state) {
  construction_alone(state, [](const Problem& p, const CostModel& m, std::int64_t* e) {
    return partition_construct(p, m, {}, e);
  });
}
BENCHMARK(BM_PartitionConstruct)->Args({100, 10})->Args({1000, 100})
    ->Unit(benchmark::kMillisecond);

// The giant route construction (giant_route.h).
void BM_GiantRouteConstruct(benchmark::State& state) {
  construction_alone(state, [](const Problem& p, const CostModel& m, std::int64_t* e) {
    return giant_route_construct(p, m, {}, e);
  });
}
BENCHMARK(BM_GiantRouteConstruct)->Args({100, 10})->Args({1000, 100})
    ->Unit(benchmark::kMillisecond);

// The local search's work for a fixed 300,000 evaluations (the greedy included), once: for
// counting instructions, which do not depend on the machine's load (docs/PERFORMANCE.md:
// valgrind --tool=lackey --basic-counts=yes csl_bench_ccs --benchmark_filter=...).
void BM_ImprovedEvaluations(benchmark::State& state) {
  const Problem p = random_problem(static_cast<int>(state.range(1)),
                                   static_cast<int>(state.range(0)), 11);
  const DubinsCostModel model;
  LocalSearchOptions options;
  options.max_evaluations = 300'000;
  double makespan = 0;
  for (auto _ : state) {
    makespan = objective(improved_allocate(p, model, {}, options)).makespan;
    benchmark::DoNotOptimize(makespan);
  }
  state.counters["makespan_s"] = makespan;
}
BENCHMARK(BM_ImprovedEvaluations)->Args({100, 10})->Args({1000, 100})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// The improved allocator on the mixed workload (mixed_workload.h; docs/CCS.md, "A mixed
// workload"): /T/A/M/MS over seeds 1-5, mix M = 0 visit points only, 1 two points to a
// line (the paper's Fig. 5), 2 points and areas half and half (Fig. 6 and 8), 3 a third
// of each kind; MS milliseconds of CPU per instance (time_budget_cpu, evaluations and
// kicks unbounded; the 100 x 10 rows also at 1 s, to tell the search's part), 0:
// best_allocate's defaults (no clock; not registered: with sweeps, 2,000,000 evaluations
// take minutes). Counters: the mean and worst
// makespan / lower bound, the greedy's mean, the bound's parts against the bound (which
// one binds), the CPU per instance of the search and of the bound.
constexpr csl::bench::Mix kMixes[] = {{100, 0}, {67, 33}, {50, 0}, {34, 33}};

void BM_MixedScale(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0)), agents = static_cast<int>(state.range(1));
  const csl::bench::Mix mix = kMixes[state.range(2)];
  const DubinsCostModel model;
  LocalSearchOptions options;
  cpu_budget(options, state.range(3));
  double to_bound = 0, worst = 0, greedy = 0, makespan = 0, bound_mean = 0, work = 0,
         visit = 0, forest = 0, turning = 0, search_cpu = 0, bound_cpu = 0, mean_plan = 0;
  for (auto _ : state) {
    to_bound = worst = greedy = makespan = bound_mean = work = visit = forest = turning = mean_plan = 0;
    search_cpu = bound_cpu = 0;
    for (unsigned seed = 1; seed <= kSeeds; ++seed) {
      const Problem p = csl::bench::mixed_workload(agents, tasks, mix, seed);
      std::clock_t start = std::clock();
      const Objective o = objective(state.range(3) > 0 ? improved_allocate(p, model, {}, options)
                                                       : best_allocate(p, model));
      const double m = o.makespan;
      search_cpu += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / kSeeds;
      start = std::clock();
      const LowerBoundParts parts = makespan_lower_bound_parts(p);
      bound_cpu += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / kSeeds;
      const double bound = parts.makespan();
      makespan += m / kSeeds;
      mean_plan += o.total_cost / p.agents.front().speed / agents / bound / kSeeds;
      bound_mean += bound / kSeeds;
      to_bound += m / bound / kSeeds;
      worst = std::max(worst, m / bound);
      greedy += objective(greedy_allocate(p, model)).makespan / bound / kSeeds;
      work += parts.total_work / bound / kSeeds;
      visit += parts.nearest_visit / bound / kSeeds;
      forest += parts.path_forest / bound / kSeeds;
      turning += parts.turning_forest / bound / kSeeds;
    }
  }
  state.counters["mean_to_bound"] = to_bound;
  state.counters["worst_to_bound"] = worst;
  state.counters["greedy_to_bound"] = greedy;
  state.counters["mean_plan_to_bound"] = mean_plan;  // the plans' mean: makespan less imbalance
  state.counters["mean_makespan_s"] = makespan;
  state.counters["mean_bound_s"] = bound_mean;
  state.counters["work_of_bound"] = work;
  state.counters["visit_of_bound"] = visit;
  state.counters["forest_of_bound"] = forest;
  state.counters["turning_of_bound"] = turning;
  state.counters["search_cpu_s"] = search_cpu;
  state.counters["bound_cpu_s"] = bound_cpu;
}
BENCHMARK(BM_MixedScale)
    ->Args({100, 10, 0, 50})->Args({100, 10, 1, 50})->Args({100, 10, 2, 50})
    ->Args({100, 10, 3, 50})
    ->Args({100, 10, 0, 1000})->Args({100, 10, 1, 1000})->Args({100, 10, 2, 1000})
    ->Args({100, 10, 3, 1000})
    ->Args({1000, 100, 0, 1000})->Args({1000, 100, 1, 1000})->Args({1000, 100, 2, 1000})
    ->Args({1000, 100, 3, 1000})
    ->Unit(benchmark::kMillisecond)->Iterations(1);
// The same run long (5 s of CPU per instance, 100 x 10, the mixes with areas): how much
// of the gap to the bound the allocator could still close (scripts/alloc-scale.sh, LONG).
BENCHMARK(BM_MixedScale)
    ->Name("BM_MixedLongSearch")
    ->Args({100, 10, 2, 5000})->Args({100, 10, 3, 5000})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// The mixed workload with every vehicle flying one of its lines or sweeps (docs/CCS.md,
// "Pinned steps on lines and sweeps"): for each vehicle in order, the nearest line or
// sweep not taken (straight line to its first point) is the step it is flying, so T - A
// tasks are open. /T/A/M/MS/V over seeds 1-5, mix M as BM_MixedScale's (1-3: with
// lines or areas), MS milliseconds of CPU per instance (0: an evaluation budget of
// 100,000, a proposer's), V: 0 nothing flown (all T tasks open, BM_MixedScale's search),
// 1 the flown step pinned as the central CCS re-plans (replan.h: a prefix of the real
// task, costed from the vehicle's pose: improved_allocate with prefixes), 2 as plan
// consensus proposes (propose: the flown step a pinned point of fixed cost, where and
// when it ends; the flown task not in the problem). Counters: the mean makespan, the
// mean evaluations and evaluations per second of CPU (V 0-1: the search's count; V 2:
// not counted), the CPU per instance.
struct Flown {
  Problem open;                    // the tasks not flown, the vehicles at their poses
  std::vector<int> task;           // [agent]: the flown task's index in the full problem
  std::vector<StepCost> step;      // [agent]: its cost and end from the vehicle's pose
};

Flown fly_nearest_lines(const Problem& full, const CostModel& model) {
  Flown f;
  std::vector<bool> taken(full.tasks.size(), false);
  for (const Agent& agent : full.agents) {
    int best = -1;
    double best_metres = 0;
    for (std::size_t t = 0; t < full.tasks.size(); ++t) {
      const csl::sim::TaskGeometry& g = full.tasks[t].geometry;
      if (taken[t] || g.kind == csl::ir::PrimitiveKind::VisitPoint) continue;
      const double metres = (g.points.front() - agent.pose.position).norm();
      if (best < 0 || metres < best_metres) {
        best = static_cast<int>(t);
        best_metres = metres;
      }
    }
    f.task.push_back(best);
    if (best >= 0) taken[best] = true;
    f.step.push_back(best >= 0 ? model.append(agent, agent.pose, full.tasks[best].geometry)
                               : StepCost{0, agent.pose});
  }
  std::vector<Task> open;
  for (std::size_t t = 0; t < full.tasks.size(); ++t) {
    if (!taken[t]) open.push_back(full.tasks[t]);
  }
  f.open = make_problem(full.agents, std::move(open));
  return f;
}

void BM_MixedPinned(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0)), agents = static_cast<int>(state.range(1));
  const csl::bench::Mix mix = kMixes[state.range(2)];
  const int variant = static_cast<int>(state.range(4));
  const DubinsCostModel model;
  LocalSearchOptions options;
  options.max_evaluations = 100'000;
  cpu_budget(options, state.range(3));
  std::vector<Problem> problems;
  std::vector<Flown> flown;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    problems.push_back(csl::bench::mixed_workload(agents, tasks, mix, seed));
    flown.push_back(fly_nearest_lines(problems.back(), model));
  }
  double makespan = 0, evaluations = 0, cpu = 0;
  for (auto _ : state) {
    makespan = evaluations = cpu = 0;
    for (unsigned i = 0; i < kSeeds; ++i) {
      const Problem& p = problems[i];
      const Flown& f = flown[i];
      LocalSearchStats stats;
      const std::clock_t start = std::clock();
      double m = 0;
      if (variant == 0) {
        m = objective(improved_allocate(p, model, {}, options, &stats)).makespan;
      } else if (variant == 1) {
        TaskOrders prefixes(p.agents.size());
        for (std::size_t a = 0; a < p.agents.size(); ++a) {
          if (f.task[a] >= 0) prefixes[a] = {f.task[a]};
        }
        m = objective(improved_allocate(p, model, prefixes, options, &stats)).makespan;
      } else {
        TaskBook book;
        auto epoch = std::make_shared<Epoch>();
        for (const Task& t : f.open.tasks) {
          book[t.id] = t.geometry;
          epoch->tasks.push_back(t.id);
        }
        std::vector<StartState> states;
        for (std::size_t a = 0; a < f.open.agents.size(); ++a) {
          const Agent& agent = f.open.agents[a];
          epoch->members.push_back(agent.id);
          StartState s;
          s.pose = agent.pose;
          s.speed = agent.speed;
          s.turn_radius = agent.turn_radius;
          s.started = f.task[a] >= 0;
          s.started_end = f.step[a].end;
          s.busy_seconds = f.step[a].cost / agent.speed;
          states.push_back(s);
        }
        m = propose(epoch, states, book, model, 0, {}, options).makespan;
      }
      cpu += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / kSeeds;
      makespan += m / kSeeds;
      evaluations += static_cast<double>(stats.evaluations) / kSeeds;
    }
  }
  state.counters["mean_makespan_s"] = makespan;
  state.counters["evaluations"] = evaluations;
  state.counters["evaluations_per_cpu_s"] = cpu > 0 ? evaluations / cpu : 0;
  state.counters["cpu_s"] = cpu;
}
BENCHMARK(BM_MixedPinned)
    ->ArgsProduct({{100}, {10}, {1, 2, 3}, {50, 0}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// Plan consensus at 100 tasks x 10 vehicles, with and without 30 % loss: rounds to agree,
// and the agreed makespan against the central improved allocator's and the lower bound.
void BM_DistributedScale(benchmark::State& state) {
  const Problem p = random_problem(10, 100, 11);
  TaskBook book;
  for (const Task& t : p.tasks) book[t.id] = t.geometry;
  const DubinsCostModel model;
  const double loss = static_cast<double>(state.range(0)) / 100;
  int rounds = 0;
  std::map<std::string, std::vector<std::string>> plans;
  std::size_t messages = 0;
  for (auto _ : state) {
    DistributedCcs run(book, model, p.agents, protocol(1), NetworkOptions{1, 0, loss, 0.25, 7});
    run.run_until_converged(1000);
    rounds = run.round();
    plans = run.plans();
    messages = run.network().sent();
  }
  TaskOrders orders(p.agents.size());
  for (std::size_t a = 0; a < p.agents.size(); ++a) {
    for (const std::string& id : plans[p.agents[a].id]) {
      for (std::size_t t = 0; t < p.tasks.size(); ++t) {
        if (p.tasks[t].id == id) orders[a].push_back(static_cast<int>(t));
      }
    }
  }
  const double makespan = objective(cost_orders(p, model, orders)).makespan;
  state.counters["rounds"] = rounds;
  state.counters["messages"] = static_cast<double>(messages);
  state.counters["to_central"] = makespan / objective(best_allocate(p, model)).makespan;
  state.counters["to_bound"] = makespan / makespan_lower_bound(p);
}
BENCHMARK(BM_DistributedScale)->Arg(0)->Arg(30)->Unit(benchmark::kMillisecond)->Iterations(1);

// Exact where it fits (docs/CCS.md): the fleet-model optimum's branch and bound, from the
// improved allocator's makespan, without a budget, on T tasks x A vehicles of the paper's
// area: the CPU time, the Dubins evaluations and how much it gains over improved.
void BM_FleetOptimum(benchmark::State& state) {
  const DubinsCostModel model;
  std::vector<Problem> problems;
  std::vector<double> improved;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    problems.push_back(random_problem(static_cast<int>(state.range(1)),
                                      static_cast<int>(state.range(0)), seed));
    improved.push_back(objective(improved_allocate(problems.back(), model)).makespan);
  }
  std::int64_t evaluations = 0, most = 0;
  double gain = 0;
  for (auto _ : state) {
    evaluations = 0;
    most = 0;
    gain = 0;
    for (std::size_t i = 0; i < problems.size(); ++i) {
      const FleetOptimum r = fleet_optimum(problems[i], model, improved[i], 1'000'000'000);
      evaluations += r.evaluations;
      most = std::max(most, r.evaluations);
      gain = std::max(gain, 1 - r.makespan / improved[i]);
    }
  }
  state.counters["evaluations_mean"] = static_cast<double>(evaluations) / 5;
  state.counters["evaluations_max"] = static_cast<double>(most);
  state.counters["best_gain"] = gain;
}
BENCHMARK(BM_FleetOptimum)
    ->Args({6, 3})->Args({8, 3})->Args({10, 3})->Args({12, 3})->Args({10, 5})->Args({10, 10})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
