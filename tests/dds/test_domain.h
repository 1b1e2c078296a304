#pragma once
// The DDS domain of a test that starts processes (tests/dds), so that tests run at once
// (ctest -j2) never share one: test `index` (0..14) gets 14 domains of its own and picks
// one by the pid, so the same test run by two builds at once shares a domain with odds
// 1 in 14 (several worktrees' suites at once; CI runs one). Indices 0..11: domains 1..168; 12..14: 190..231 (the engine
// port tests, engine_port_test.cpp, use 170..189). CycloneDDS allows 0..232; 232 is
// scripts/dds-failover.sh's (so a measurement does not meet a test's processes).
// In use: 0..7 and 10..12 the process tests (dds_process_test.cpp), 8 plan consensus,
// 9 cslexp table2 (dds_table2_test.cpp), 13 a hung vehicle that resumes.
#include <unistd.h>

namespace csl::dds::testing {

inline int test_domain(int index) {
  const int base = index < 12 ? 1 + 14 * index : 190 + 14 * (index - 12);
  return base + static_cast<int>(::getpid() % 14);
}

}  // namespace csl::dds::testing
