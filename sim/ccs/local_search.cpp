// The local search's driver (local_search.h): descents and kicks within the budgets, and
// the allocators over it (improved_allocate, best_allocate, allocate). The state and its
// moves: local_search_state.h.
#include "sim/ccs/local_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <utility>

#include "sim/ccs/construction.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/giant_route.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search_deadline.h"
#include "sim/ccs/local_search_prepared_model.h"
#include "sim/ccs/local_search_state.h"

namespace csl::ccs {

using local_search_internal::Deadline;

namespace {

Allocation improve_until(const Problem& problem, const CostModel& model,
                         const Allocation& start, const std::vector<int>& pinned,
                         const LocalSearchOptions& options,
                         const Deadline& deadline, LocalSearchStats* stats) {
  LocalSearchStats local;
  LocalSearchStats& s = stats ? *stats : local;
  Allocation baseline = cost_orders(problem, model, task_orders(start));
  if (problem.agents.empty()) return baseline;
  local_search_internal::LocalSearch search(problem, model, pinned, options, deadline, s);
  search.reset(task_orders(start));
  const Objective start_rank = search.ranked();
  search.descend();
  TaskOrders best = search.orders();
  Objective best_objective = search.ranked();  // the makespan, then the tie-break
  std::mt19937 rng(options.seed);  // fixed: the search is deterministic
  for (int k = 0; k < options.kicks && !search.exhausted(); ++k) {
    search.reset(best);
    search.settled();  // best is a local optimum: the descent starts from the kicked plans
    const bool kicked = options.kick == LocalSearchOptions::Kick::RuinRecreate
                            ? search.ruin_and_recreate(rng)
                            : search.kick(rng, 1 + k % 3);
    if (!kicked) break;
    search.descend();
    if (better(search.ranked(), best_objective)) {
      best = search.orders();
      best_objective = search.ranked();
      ++s.kicks_improved;
    }
  }
  // By the search's ranking (with the total cost's tie-break, the objective's own), so a
  // same-makespan allocation that the longest plans' tie-break prefers is kept.
  return better(best_objective, start_rank) ? cost_orders(problem, model, best) : baseline;
}

// The options with Auto resolved for this problem (tasks_spread_out computed once): the
// search and the start read only Greedy / Better, TotalCost / LongestPlans and Moves /
// RuinRecreate.
LocalSearchOptions resolved(const Problem& problem, const CostModel& model,
                            LocalSearchOptions options) {
  using Construction = LocalSearchOptions::Construction;
  using TieBreak = LocalSearchOptions::TieBreak;
  using Kick = LocalSearchOptions::Kick;
  const int tasks = static_cast<int>(problem.tasks.size());
  const bool construct =
      options.construction == Construction::Auto && tasks > options.partition_above;
  const bool tie = options.tie_break == TieBreak::Auto && tasks > options.longest_plans_above;
  const bool kick = options.kick == Kick::Auto;
  const bool spread = (construct || tie || kick) && tasks_spread_out(problem, model);
  if (options.construction == Construction::Auto) {
    options.construction = construct && spread ? Construction::Better : Construction::Greedy;
  }
  if (options.tie_break == TieBreak::Auto) {
    options.tie_break = tie && spread ? TieBreak::LongestPlans : TieBreak::TotalCost;
  }
  if (kick) options.kick = spread ? Kick::RuinRecreate : Kick::Moves;
  return options;
}

}  // namespace

Allocation improve_allocation(const Problem& problem, const CostModel& model,
                              const Allocation& start, const std::vector<int>& pinned,
                              const LocalSearchOptions& options, LocalSearchStats* stats) {
  const Deadline deadline(options);
  return improve_until(problem, model, start, pinned, resolved(problem, model, options), deadline,
                       stats);
}

bool tasks_spread_out(const Problem& problem, const CostModel& model) {
  const std::vector<Task>& tasks = problem.tasks;
  const int n = static_cast<int>(tasks.size());
  if (n < 2 || problem.agents.empty()) return false;
  for (const Task& t : tasks) {
    if (t.geometry.kind != ir::PrimitiveKind::VisitPoint || t.geometry.points.empty()) return false;
  }
  double radius = 0;
  for (const Agent& a : problem.agents) radius = std::max(radius, model.turn_radius(a));
  if (radius <= 0) return true;  // no turns: any spacing is spread out, nothing to sample
  const int sample = std::min(n, kSpreadSample);
  std::vector<double> nearest;
  nearest.reserve(static_cast<std::size_t>(sample));
  for (int k = 0; k < sample; ++k) {
    const int i = static_cast<int>(static_cast<std::int64_t>(k) * n / sample);
    const sim::Vec2& p = tasks[i].geometry.points.front();
    double least = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      if (j != i) least = std::min(least, (tasks[j].geometry.points.front() - p).squaredNorm());
    }
    nearest.push_back(least);
  }
  const auto middle = nearest.begin() + sample / 2;
  std::nth_element(nearest.begin(), middle, nearest.end());
  return std::sqrt(*middle) >= kSpreadTurnRadii * radius;
}

namespace {

// The start options.construction asks for where a construction applies (nothing pinned,
// above the size it asks for; construction.h, giant_route.h), the best of its candidates;
// nothing for the greedy's start (with the prefixes pinned).
std::optional<Allocation> constructed_start(const Problem& problem, const CostModel& model,
                                            const TaskOrders& prefixes,
                                            const LocalSearchOptions& options,
                                            std::int64_t& evaluations) {
  using Construction = LocalSearchOptions::Construction;
  const bool nothing_pinned = std::all_of(prefixes.begin(), prefixes.end(),
                                          [](const std::vector<int>& p) { return p.empty(); });
  if (!nothing_pinned) return std::nullopt;
  const int tasks = static_cast<int>(problem.tasks.size());
  const Construction construction = options.construction;  // resolved: never Auto
  const bool large = tasks > options.partition_above;
  const bool partition = construction == Construction::Partition ||
                         ((construction == Construction::Better ||
                           construction == Construction::Best) && large);
  const bool giant = construction == Construction::GiantRoute ||
                     (construction == Construction::Best && large);
  if (!partition && !giant) return std::nullopt;
  std::vector<Allocation> starts;  // the first of equal ones is kept: the greedy's first
  if (construction == Construction::Better || construction == Construction::Best) {
    starts.push_back(greedy_allocate(problem, model));
  }
  if (partition) {
    if (std::optional<TaskOrders> orders = partition_construct(problem, model, {}, &evaluations)) {
      starts.push_back(cost_orders(problem, model, *orders));
    }
  }
  if (giant) {
    if (std::optional<TaskOrders> orders =
            giant_route_construct(problem, model, {}, &evaluations)) {
      starts.push_back(cost_orders(problem, model, *orders));
    }
  }
  const bool with_greedy =
      construction == Construction::Better || construction == Construction::Best;
  if (starts.size() == (with_greedy ? 1u : 0u)) return std::nullopt;  // not all visit points
  std::size_t best = 0;
  for (std::size_t k = 1; k < starts.size(); ++k) {
    if (better(objective(starts[k]), objective(starts[best]))) best = k;
  }
  return std::move(starts[best]);
}

Allocation improved_allocate_with(const Problem& problem, const CostModel& model,
                                  const TaskOrders& prefixes, const LocalSearchOptions& options,
                                  const Deadline& deadline, LocalSearchStats* stats) {
  // The construction's evaluations count in the search's budget.
  LocalSearchStats local;
  LocalSearchStats& s = stats ? *stats : local;
  if (std::optional<Allocation> start =
          constructed_start(problem, model, prefixes, options, s.evaluations)) {
    return improve_until(problem, model, *start, {}, options, deadline, &s);
  }
  const Allocation greedy = greedy_allocate(problem, model, prefixes);
  // The pinned steps are the prefix tasks the greedy kept (valid, not duplicated).
  std::vector<int> pinned(problem.agents.size(), 0);
  for (std::size_t a = 0; a < pinned.size() && a < prefixes.size(); ++a) {
    const std::vector<PlanStep>& steps = greedy.plans[a].steps;
    int k = 0;  // prefix entries the greedy dropped (invalid, taken) are skipped
    for (int t : prefixes[a]) {
      if (k < static_cast<int>(steps.size()) && steps[k].task == t) ++k;
    }
    pinned[a] = k;
  }
  return improve_until(problem, model, greedy, pinned, options, deadline, &s);
}

}  // namespace

Allocation improved_allocate(const Problem& problem, const CostModel& model,
                             const TaskOrders& prefixes, const LocalSearchOptions& options,
                             LocalSearchStats* stats) {
  const Deadline deadline(options);  // the preparation counts in the time budget
  // Lines and sweeps priced with their executions computed once (the same prices).
  const PreparedTravelModel prepared(problem, model);
  return improved_allocate_with(problem, prepared.active() ? prepared : model, prefixes,
                                resolved(problem, model, options), deadline, stats);
}

Allocation best_allocate(const Problem& problem, const CostModel& model,
                         const TaskOrders& prefixes, const ExactFitOptions& exact,
                         const LocalSearchOptions& options) {
  Allocation best = improved_allocate(problem, model, prefixes, options);
  std::size_t pinned = 0;
  for (const std::vector<int>& p : prefixes) pinned += p.size();
  const std::size_t open = problem.tasks.size() - std::min(pinned, problem.tasks.size());
  if (open == 0 || open > static_cast<std::size_t>(std::max(0, exact.max_tasks))) return best;
  // The prefixes the greedy kept (it drops invalid or repeated entries): the pinned steps.
  TaskOrders kept(problem.agents.size());
  for (std::size_t a = 0; a < kept.size() && a < prefixes.size(); ++a) {
    const std::vector<PlanStep>& steps = best.plans[a].steps;
    for (int t : prefixes[a]) {
      if (kept[a].size() < steps.size() && steps[kept[a].size()].task == t) kept[a].push_back(t);
    }
  }
  const FleetOptimum optimum = fleet_optimum(problem, model, objective(best).makespan,
                                             exact.max_evaluations, kept);
  if (!optimum.orders) return best;
  Allocation exact_allocation = cost_orders(problem, model, *optimum.orders);
  return better(objective(exact_allocation), objective(best)) ? exact_allocation : best;
}

Allocation allocate(AllocatorKind kind, const Problem& problem, const CostModel& model,
                    const TaskOrders& prefixes) {
  switch (kind) {
    case AllocatorKind::Greedy:
      return greedy_allocate(problem, model, prefixes);
    case AllocatorKind::Improved:
      return best_allocate(problem, model, prefixes);
  }
  return greedy_allocate(problem, model, prefixes);
}

}  // namespace csl::ccs
