#pragma once
// The machinery of the exact allocators (exact.h), independent of the cost model.
//
// n tasks, each with H "states" (how the agent leaves the task: one state for point-mass,
// one per discretised heading for Dubins); state s belongs to task s / H. For one agent:
//   start[s]         metres from the agent's pose to state s, when more steps follow;
//   start_final[j]   metres from the agent's pose to task j when it is the route's last;
//   leg[s * nH + s'] metres from state s to state s';
//   leg_final[s * n + j] metres from state s to task j when j is the last.
#include <utility>
#include <vector>

namespace csl::ccs::detail {

struct RouteCosts {
  int tasks = 0;
  int states_per_task = 1;
  std::vector<double> start, start_final, leg, leg_final;
};

// The best open route of one agent through every subset S of the tasks (bit j = task j).
class SubsetRoutes {
 public:
  explicit SubsetRoutes(const RouteCosts& costs);
  [[nodiscard]] double cost(unsigned subset) const { return best_[subset]; }
  // The route through `subset`: (task, state) per step; the last step's state is -1.
  [[nodiscard]] std::vector<std::pair<int, int>> route(unsigned subset) const;

 private:
  int n_, h_;
  std::vector<double> g_;        // [subset * nH + s]: cheapest path through subset ending in s
  std::vector<int> g_parent_;    // previous state, -1: from the start
  std::vector<double> best_;     // per subset
  std::vector<int> best_parent_; // state before the last task, -1: from the start
  std::vector<int> best_last_;   // the last task
};

// The best assignment of disjoint subsets covering all tasks to the agents, for the
// objective (makespan, then total cost); speeds in m/s. The subset of each agent.
std::vector<unsigned> best_partition(const std::vector<SubsetRoutes>& routes,
                                     const std::vector<double>& speeds, int tasks);

}  // namespace csl::ccs::detail
