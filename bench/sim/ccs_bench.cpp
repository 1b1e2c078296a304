// CCS allocation benchmarks (docs/CCS.md, "Complexity"): the incremental greedy on
// 1,000 tasks x 100 vehicles (target < 100 ms), with Dubins and point-mass costs; the
// exact solvers on 10 tasks x 3 vehicles; re-planning; the distributed protocol, also at
// fleet scale (100 to 1,000 vehicles x 100 tasks).
#include <benchmark/benchmark.h>

#include <ctime>
#include <random>

#include "sim/ccs/distributed.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/exact.h"
#include "sim/ccs/exact_dubins.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/replan.h"

namespace {

using namespace csl::ccs;

Problem random_problem(int agents, int tasks, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0, 10000);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  std::vector<Agent> as;
  for (int i = 0; i < agents; ++i) {
    as.push_back(Agent{"a" + std::to_string(1000 + i),
                       csl::sim::Pose{csl::sim::Vec2(coord(rng), coord(rng)), angle(rng)}, 20, 150});
  }
  std::vector<Task> ts;
  for (int i = 0; i < tasks; ++i) {
    csl::sim::TaskGeometry g;
    g.points = {csl::sim::Vec2(coord(rng), coord(rng))};
    ts.push_back(Task{"t" + std::to_string(10000 + i), g});
  }
  return make_problem(std::move(as), std::move(ts));
}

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

void BM_DistributedLoss30(benchmark::State& state) {
  const Problem p = random_problem(5, 50, 3);
  TaskBook book;
  for (const Task& t : p.tasks) book[t.id] = t.geometry;
  const DubinsCostModel model;
  int rounds = 0;
  for (auto _ : state) {
    DistributedCcs run(book, model, p.agents, ProtocolOptions{1.5, 60},
                       NetworkOptions{1, 0, 0.3, 0.25, 7});
    run.run_until_converged(10000);
    rounds = run.round();
  }
  state.counters["rounds"] = rounds;
}
BENCHMARK(BM_DistributedLoss30)->Unit(benchmark::kMillisecond);

// The distributed protocol at fleet scale: N vehicles x 100 tasks, no loss, from the
// first round until every agent agrees. Counters: the rounds it took; the CPU time of
// one round of the whole simulation (every vehicle's agent, and every delivery, in this
// one process) and of one vehicle's share of it, which is what a vehicle computes per
// cycle when each runs its own agent. Max RSS of one size:
//   /usr/bin/time -v build/bench/sim/csl_bench_ccs --benchmark_filter=BM_DistributedFleet/200/
void BM_DistributedFleet(benchmark::State& state) {
  const int vehicles = static_cast<int>(state.range(0));
  const Problem p = random_problem(vehicles, 100, 4);
  TaskBook book;
  for (const Task& t : p.tasks) book[t.id] = t.geometry;
  const DubinsCostModel model;
  int rounds = 0;
  double cpu_seconds = 0;
  for (auto _ : state) {
    DistributedCcs run(book, model, p.agents, ProtocolOptions{1.5, 60},
                       NetworkOptions{1, 0, 0, 0.25, 7});
    const std::clock_t start = std::clock();
    run.run_until_converged(10000);
    cpu_seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    rounds = run.round();
  }
  const double round_ms = 1e3 * cpu_seconds / static_cast<double>(state.iterations()) / rounds;
  state.counters["rounds"] = rounds;
  state.counters["round_ms"] = round_ms;
  state.counters["vehicle_round_ms"] = round_ms / vehicles;
}
BENCHMARK(BM_DistributedFleet)->Arg(100)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
