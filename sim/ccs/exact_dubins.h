#pragma once
// The exact Dubins allocator for small problems (see exact.h for the method and the
// heading discretisation). Needs csl_sim_geometry.
#include <optional>

#include "sim/ccs/exact.h"

namespace csl::ccs {

inline constexpr int kDefaultExactHeadings = 8;

// Nothing when there are more than kExactMaxTasks tasks or a task is not a visit point.
// Plan steps: costs are the discretised legs (the last of each plan to a free heading).
[[nodiscard]] std::optional<Allocation> exact_dubins(const Problem& problem,
                                                     int headings = kDefaultExactHeadings);

}  // namespace csl::ccs
