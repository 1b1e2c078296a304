#pragma once
// `cslc state`'s text form: the live state as tables. The task table is summary.txt's
// (sim/runner/summary.h: the same rows from the same journal history, here the server's
// /api/v1/history, with the live statuses of /api/v1/state); the vehicles and the
// controller as tables in the same style.
#include <optional>
#include <string>
#include <string_view>

namespace csl::client {

struct StateParts {
  bool tasks = true;
  bool vehicles = true;
  bool controller = true;
};

// state: GET /api/v1/state's answer; history: GET /api/v1/history's (for the tasks; may be
// empty when parts.tasks is off). nullopt with `error` when either is not that JSON.
std::optional<std::string> state_text(std::string_view state, std::string_view history,
                                      const StateParts& parts, std::string& error);

}  // namespace csl::client
