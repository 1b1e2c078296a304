#pragma once
// The DDS domain of a test that starts processes (tests/dds), so that tests run at once
// (ctest -j2) never share one: test `index` (0..16) gets domains of its own and picks one
// by the pid, so the same test run by two builds at once shares a domain with odds 1 in
// 14 (indices 0..11: domains 1..168, 14 each) or 1 in 10 (12..15: domains 190..229, 10
// each) (several worktrees' suites at once; CI runs one). The engine port tests,
// engine_port_test.cpp, use 170..189 and 230..231. CycloneDDS allows 0..232; 232 is
// scripts/dds-failover.sh's (so a measurement does not meet a test's processes).
// In use: 0..7 and 10..12 the process tests (dds_process_test.cpp), 8 plan consensus,
// 9 cslexp table2 (dds_table2_test.cpp), 13 a hung vehicle that resumes, 14 a second
// process with a vehicle's id, 15 a vehicle restarted after kill -9, 16 a one-way link
// (domain 169 alone: the one left between the ranges, so two builds' runs of it share it).
#include <unistd.h>

namespace csl::dds::testing {

inline int test_domain(int index) {
  if (index == 16) return 169;
  if (index < 12) return 1 + 14 * index + static_cast<int>(::getpid() % 14);
  return 190 + 10 * (index - 12) + static_cast<int>(::getpid() % 10);
}

}  // namespace csl::dds::testing
