#include "sim/ccs/route_dp.h"

#include <algorithm>
#include <limits>

#include "sim/ccs/plan.h"

namespace csl::ccs::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

SubsetRoutes::SubsetRoutes(const RouteCosts& c) : n_(c.tasks), h_(c.states_per_task) {
  const int nh = n_ * h_;
  const unsigned subsets = 1u << n_;
  g_.assign(static_cast<std::size_t>(subsets) * nh, kInf);
  g_parent_.assign(g_.size(), -1);
  best_.assign(subsets, kInf);
  best_parent_.assign(subsets, -1);
  best_last_.assign(subsets, -1);
  best_[0] = 0;
  for (int s = 0; s < nh; ++s) g_[(1u << (s / h_)) * nh + s] = c.start[s];
  for (unsigned set = 1; set < subsets; ++set) {
    const double* row = &g_[static_cast<std::size_t>(set) * nh];
    for (int s = 0; s < nh; ++s) {
      if (!(set & (1u << (s / h_))) || row[s] == kInf) continue;
      for (int j = 0; j < n_; ++j) {
        if (set & (1u << j)) continue;
        const unsigned next = set | (1u << j);
        // j last: closes a route through `next`.
        const double fin = row[s] + c.leg_final[static_cast<std::size_t>(s) * n_ + j];
        if (fin < best_[next]) {
          best_[next] = fin;
          best_parent_[next] = s;
          best_last_[next] = j;
        }
        double* out = &g_[static_cast<std::size_t>(next) * nh];
        const double* leg = &c.leg[static_cast<std::size_t>(s) * nh];
        for (int k = j * h_; k < (j + 1) * h_; ++k) {
          const double v = row[s] + leg[k];
          if (v < out[k]) {
            out[k] = v;
            g_parent_[static_cast<std::size_t>(next) * nh + k] = s;
          }
        }
      }
    }
  }
  for (int j = 0; j < n_; ++j) {
    const unsigned one = 1u << j;
    if (c.start_final[j] <= best_[one]) {
      best_[one] = c.start_final[j];
      best_parent_[one] = -1;
      best_last_[one] = j;
    }
  }
}

std::vector<std::pair<int, int>> SubsetRoutes::route(unsigned subset) const {
  std::vector<std::pair<int, int>> steps;
  if (subset == 0) return steps;
  const int nh = n_ * h_;
  steps.emplace_back(best_last_[subset], -1);
  unsigned set = subset & ~(1u << best_last_[subset]);
  int s = best_parent_[subset];
  while (s >= 0) {
    steps.emplace_back(s / h_, s);
    const int prev = g_parent_[static_cast<std::size_t>(set) * nh + s];
    set &= ~(1u << (s / h_));
    s = prev;
  }
  std::reverse(steps.begin(), steps.end());
  return steps;
}

namespace {

struct PartitionSearch {
  const std::vector<SubsetRoutes>& routes;
  const std::vector<double>& speeds;
  std::vector<unsigned> current, best;
  Objective best_objective{kInf, kInf};

  void search(std::size_t agent, unsigned remaining, Objective partial) {
    if (partial.makespan > best_objective.makespan * (1 + kObjectiveEpsilon)) return;
    const std::size_t last = routes.size() - 1;
    if (agent == last) {
      const double cost = routes[agent].cost(remaining);
      const Objective o{std::max(partial.makespan, cost / speeds[agent]),
                        partial.total_cost + cost};
      if (best.empty() || better(o, best_objective)) {
        current[agent] = remaining;
        best = current;
        best_objective = o;
      }
      return;
    }
    // Every submask of `remaining`, including the empty one.
    for (unsigned sub = remaining;; sub = (sub - 1) & remaining) {
      const double cost = routes[agent].cost(sub);
      current[agent] = sub;
      search(agent + 1, remaining & ~sub,
             Objective{std::max(partial.makespan, cost / speeds[agent]),
                       partial.total_cost + cost});
      if (sub == 0) break;
    }
  }
};

}  // namespace

std::vector<unsigned> best_partition(const std::vector<SubsetRoutes>& routes,
                                     const std::vector<double>& speeds, int tasks) {
  if (routes.empty()) return {};
  PartitionSearch search{routes, speeds, std::vector<unsigned>(routes.size(), 0), {}, {}};
  search.best_objective = Objective{kInf, kInf};
  search.search(0, (1u << tasks) - 1, Objective{});
  return search.best;
}

}  // namespace csl::ccs::detail
