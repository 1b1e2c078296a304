// Simulation speed: one simulated hour of a 10-vehicle fleet flying visit-point tasks
// (each vehicle gets a new random point, 1 to 3 km away, whenever it is done), at the
// fixed integration step. Target: well under 1 s of wall time per simulated hour.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "sim/fleet/fleet.h"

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

}  // namespace

BENCHMARK_MAIN();
