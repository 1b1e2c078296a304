#pragma once
// Exporting the bounded abstract model to Promela, for spin (docs/ANALYSIS.md,
// "Cross-check with spin"). It is the model of the bounded search: per mission the
// tokened tasks by status, each count 0..bound exact and bound + 1 standing for "more"
// (incrementing "more" stays "more"; decrementing it gives "more" or bound), one bit per
// timer arc. One process chooses environment moves and firings. In a complete search
// (spin -o3 -a, so that statements are not merged; ./pan -c0) spin reports:
//   - a dead transition as the unreached statement `t_fired = K` (K: its index below);
//   - a reachable deadlock as an invalid end state (the loop's `STUCK -> break`).
// The export covers the whole controller (all components in one process).
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/model.h"
#include "ir/net.h"

namespace csl::analysis {

struct PromelaOptions {
  std::uint32_t bound = 2;
};

struct PromelaModel {
  std::string text;
  std::vector<std::string> transitions;  // index K = the value of t_fired when it fires
};

PromelaModel to_promela(const ir::Net& net, const Marking& marking, const PromelaOptions& options);

// What spin's pan output says: the indices of unreached `t_fired = K` statements and
// the number of errors (invalid end states). complete: the search finished (no "max
// search depth too small", no "Search not completed").
struct PanVerdict {
  bool complete = false;
  std::size_t errors = 0;
  std::vector<std::size_t> unreached_transitions;
};
PanVerdict parse_pan_output(const std::string& output);

}  // namespace csl::analysis
