#pragma once
// Inverse trigonometry two values at a time, without data-dependent branches: SLEEF's
// SIMD functions (3.5 ULP) on x86-64, the C library elsewhere. The Dubins kernels solve
// their words in pairs (LSR with RSL, RLR with LRL, a turn left with a turn right) and
// pay for one call per pair;
// with random inputs the C library's branches mispredict and cost more than the
// arithmetic (docs/PERFORMANCE.md). Internal to csl_sim_geometry.
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <sleef.h>
#endif

namespace csl::sim::angle_pairs {

struct Pair {
  double first = 0;
  double second = 0;
};

#if defined(__SSE2__)

inline __m128d to_vector(Pair p) { return _mm_set_pd(p.second, p.first); }

inline Pair to_pair(__m128d v) {
  Pair p;
  _mm_storel_pd(&p.first, v);
  _mm_storeh_pd(&p.second, v);
  return p;
}

inline Pair atan2(Pair y, Pair x) { return to_pair(Sleef_atan2d2_u35(to_vector(y), to_vector(x))); }
inline Pair acos(Pair x) { return to_pair(Sleef_acosd2_u35(to_vector(x))); }
inline void sincos(Pair x, Pair& sin, Pair& cos) {
  const Sleef___m128d_2 r = Sleef_sincosd2_u35(to_vector(x));
  sin = to_pair(r.x);
  cos = to_pair(r.y);
}

#else

inline Pair atan2(Pair y, Pair x) {
  return {std::atan2(y.first, x.first), std::atan2(y.second, x.second)};
}
inline Pair acos(Pair x) { return {std::acos(x.first), std::acos(x.second)}; }
inline void sincos(Pair x, Pair& sin, Pair& cos) {
  sin = {std::sin(x.first), std::sin(x.second)};
  cos = {std::cos(x.first), std::cos(x.second)};
}

#endif

}  // namespace csl::sim::angle_pairs
