#pragma once
// cslexp: the paper's experiment on the command line (docs/EXPERIMENTS.md).
//
//   cslexp table2  [--seed N] [--batches N] [--allocator distributed,greedy,improved]
//                  [--loss P] [--latency N] --out DIR [--work-dir DIR] [--headings H] [--example-batch N] [--quiet]
//                  [--transport inprocess|dds [--speed X] [--domain N] [--dds-config FILE]
//                   [--cslfleet PATH]]
//   cslexp quality [--seed N] [--seeds K] [--batches N] [--headings H] --out DIR [--quiet]
//
// table2 runs the engine and the simulated fleet (one run per allocator), prints Table II
// beside the paper's and the allocation quality, and writes the CSVs and the figures into
// --out. With --transport dds the one engine run is the distributed CCS of vehicle
// processes over DDS (dds_fleet.h: cslfleet starts them; --cslfleet PATH, default the
// one beside this program, child_process.h), paced by the wall clock at --speed. quality runs only the allocation study (no engine). Progress
// goes to `err`.
// Exit codes (driver/command_line.h): 0 ok, 1 runtime error, 2 usage.
#include <iosfwd>

namespace csl::driver {

int run_cslexp(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace csl::driver
