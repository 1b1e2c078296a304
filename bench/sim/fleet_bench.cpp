// Simulation speed: one simulated hour of a 10-vehicle fleet flying visit-point tasks
// (each vehicle gets a new random point, 1 to 3 km away, whenever it is done), at the
// fixed integration step. Target: well under 1 s of wall time per simulated hour. And
// what pricing a sweep at the lane limit costs (ir::PrimitiveLimits: the most a
// Publisher's cycle can be asked to expand one task into).
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "sim/fleet/fleet.h"
#include "sim/geometry/task_geometry.h"

namespace {

using namespace csl::sim;

void BM_FleetHourVisitPoints(benchmark::State& state) {
  const int vehicles = static_cast<int>(state.range(0));
  long done = 0;
  for (auto _ : state) {
    Fleet fleet(LocalFrame(35.7167, -120.7636));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> coord(-3000, 3000);
    int next_task = 0;
    auto new_task = [&] {
      PlannedTask t;
      t.id = "t" + std::to_string(next_task++);
      t.geometry.kind = csl::ir::PrimitiveKind::VisitPoint;
      t.geometry.points = {Vec2(coord(rng), coord(rng))};
      return t;
    };
    for (int i = 0; i < vehicles; ++i) {
      VehicleParams params;
      params.track_sample_period = 5;
      fleet.join("uav" + std::to_string(i), {Vec2(coord(rng), coord(rng)), 0}, params)
          ->assign_plan({new_task()});
    }
    // The CCS would be consulted every second; here a done vehicle gets a new point.
    for (int second = 0; second < 3600; ++second) {
      for (const VehicleEvent& e : fleet.step(1.0)) {
        if (e.kind != VehicleEventKind::TaskDone) continue;
        ++done;
        fleet.find(e.vehicle_id)->assign_plan({new_task()});
      }
    }
    benchmark::DoNotOptimize(fleet.vehicles().front().pose());
  }
  state.counters["tasks_done_per_hour"] =
      benchmark::Counter(static_cast<double>(done) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_FleetHourVisitPoints)->Arg(10)->Unit(benchmark::kMillisecond);

// One task_cost of a sweep area flown in `lanes` lanes (a 10 km square); 1,000 is the
// default limit, what a 60 x 20 degree area at WIDTH 0.2 m is capped to.
void BM_SweepCostAtLaneCount(benchmark::State& state) {
  TaskGeometry sweep;
  sweep.kind = csl::ir::PrimitiveKind::SweepArea;
  sweep.points = {Vec2(0, 0), Vec2(10000, 0), Vec2(10000, 10000), Vec2(0, 10000)};
  sweep.width = 10000.0 / static_cast<double>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(task_cost(sweep, Pose{Vec2(-500, 0), 0}, 100));
}
BENCHMARK(BM_SweepCostAtLaneCount)->Arg(100)->Arg(1'000)->Arg(10'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
