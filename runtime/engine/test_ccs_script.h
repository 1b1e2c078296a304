#pragma once
// The script of a TestCcs: a small text file, one command a line, '#' starts a comment.
//
//   at T assign TASK AGENT [step N] [cost C]   at time T, TASK is assigned to AGENT
//   at T done TASK                             at time T, TASK is done
//   at T todo TASK                             at time T, TASK goes back to todo (agent left)
//   rule assign AGENT after D                  every todo task is assigned to AGENT once it
//                                              has been todo for D seconds
//   rule done after E                          every assigned task (not TRACK) is done once
//                                              it has been assigned for E seconds
//
// Times are seconds of the run (cycle times). A scripted event happens in the cycle
// whose time is the first >= T.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/vocabulary.h"
#include "support/diagnostics.h"

namespace csl::runtime {

struct ScriptEvent {
  double time = 0;
  ir::TaskStatus status = ir::TaskStatus::Assigned;  // Assigned, Done or Todo
  std::string task;
  std::string agent;  // Assigned only
  int step = 0;
  double cost = 0;
  Location location;
};

struct TestCcsScript {
  std::vector<ScriptEvent> events;        // sorted by time (stable)
  std::optional<std::string> rule_agent;  // rule assign AGENT after D
  double rule_assign_after = 0;
  std::optional<double> rule_done_after;  // rule done after E
};

// Parses a script (file already in `sources`); errors go to `diags` with line and column.
std::optional<TestCcsScript> parse_test_ccs_script(const SourceManager& sources, SourceId file,
                                                   Diagnostics& diags);

}  // namespace csl::runtime
