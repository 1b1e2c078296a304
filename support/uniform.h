#pragma once
// Uniform random numbers that are the same on every compiler and standard library: a
// mt19937_64 (whose output the standard fixes) with its own mapping, the top 53 bits of
// each draw to [0, 1). The std distributions are not used because their output is left
// to the library. For generated workloads that must repeat exactly (the paper's
// experiment, experiment/workload.cpp; the allocator's benchmarks).
#include <cstdint>
#include <random>

namespace csl {

class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : rng_(seed) {}
  double next() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double between(double lo, double hi) { return lo + (hi - lo) * next(); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace csl
