#pragma once
// The DDS domain of a test that starts processes (tests/dds), so that tests run at once
// (ctest -j2, or two builds' tests) never share one: test `index` (0..9) gets 20 domains
// and picks one by the pid. Indices 0..7: domains 1..160; 8 and 9: 190..229 (the engine
// port tests, engine_port_test.cpp, use 170..189). CycloneDDS allows 0..232.
#include <unistd.h>

namespace csl::dds::testing {

inline int test_domain(int index) {
  const int base = index < 8 ? 1 + 20 * index : 190 + 20 * (index - 8);
  return base + static_cast<int>(::getpid() % 20);
}

}  // namespace csl::dds::testing
