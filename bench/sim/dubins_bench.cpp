// Dubins paths per second on one core: the allocator's inner loop (dubins_length), the
// full shortest path with its word (dubins_shortest), and the free-heading path to a
// point (dubins_to_point). Pairs are random, spread over a few turn radii to a few km,
// so that all words occur. 65,536 of them: with a few thousand the CPU's branch
// predictor learns the repeating sequence and the figures flatter (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

#include "sim/geometry/dubins.h"

namespace {

using csl::sim::Pose;
using csl::sim::Vec2;

constexpr std::size_t kPairs = 65536;

std::vector<std::pair<Pose, Pose>> make_pairs(double spread) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coord(-spread, spread), angle(0, 2 * std::numbers::pi);
  std::vector<std::pair<Pose, Pose>> pairs(kPairs);
  for (auto& [a, b] : pairs) {
    a = {Vec2(coord(rng), coord(rng)), angle(rng)};
    b = {Vec2(coord(rng), coord(rng)), angle(rng)};
  }
  return pairs;
}

void BM_DubinsLength(benchmark::State& state) {
  const auto pairs = make_pairs(static_cast<double>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ % kPairs];
    benchmark::DoNotOptimize(csl::sim::dubins_length(a, b, 100));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_DubinsLength)->Arg(300)->Arg(3000);

// As the exact allocator calls it: the poses prepared once and measured against each
// other many times.
void BM_DubinsLengthPrepared(benchmark::State& state) {
  std::vector<std::pair<csl::sim::PreparedPose, csl::sim::PreparedPose>> pairs;
  for (const auto& [a, b] : make_pairs(static_cast<double>(state.range(0)))) {
    pairs.emplace_back(csl::sim::PreparedPose(a), csl::sim::PreparedPose(b));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ % kPairs];
    benchmark::DoNotOptimize(csl::sim::dubins_length(a, b, 100));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_DubinsLengthPrepared)->Arg(300)->Arg(3000);

void BM_DubinsShortest(benchmark::State& state) {
  const auto pairs = make_pairs(3000);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ % kPairs];
    benchmark::DoNotOptimize(csl::sim::dubins_shortest(a, b, 100));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_DubinsShortest);

void BM_DubinsToPoint(benchmark::State& state) {
  const auto pairs = make_pairs(3000);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ % kPairs];
    benchmark::DoNotOptimize(csl::sim::dubins_to_point(a, b.position, 100));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_DubinsToPoint);

}  // namespace

BENCHMARK_MAIN();
