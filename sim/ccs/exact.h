#pragma once
// Exact allocators for small problems (up to kExactMaxTasks tasks), for the same
// objective as the greedy (plan.h: minimise the makespan, then the total cost), used
// to measure how far the greedy is from optimal (the paper's comparison with the
// "point-mass modelled optimal solution").
//
// Method: for each agent, a Held-Karp DP over subsets gives the cheapest open route from
// the agent's pose through each subset S of tasks (any order): O(2^n * n^2 * H^2) per
// agent. Then every assignment of disjoint subsets to agents is enumerated (A^n leaves,
// 3^10 = 59,049 for 10 tasks and 3 agents), pruned when the partial makespan already
// exceeds the best, and the lexicographic (makespan, total cost) best is kept. Since a
// route's cost for an agent is the same whatever the other agents do, this is exact.
//
// Point-mass: straight lines (PointMassCostModel), one state per task (its end does not
// depend on the approach). Travel tasks only.
//
// Dubins (exact_dubins.h): visit points only; the heading at each visited point is one of
// H evenly spaced headings (k * 2*pi / H), except at the last point of each route, where
// the heading is free (dubins_to_point). Exact over that discretisation. Its makespan is
// never above the greedy's under HeadingGridDubinsCostModel with the same H, whose plans
// lie in that space.
#include <optional>

#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs {

inline constexpr int kExactMaxTasks = 16;

// Nothing when there are more than kExactMaxTasks tasks or a track task.
[[nodiscard]] std::optional<Allocation> exact_point_mass(const Problem& problem);

}  // namespace csl::ccs
