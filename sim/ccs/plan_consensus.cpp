#include "sim/ccs/plan_consensus.h"

#include <algorithm>
#include <unordered_map>

#include "sim/ccs/local_search_prepared_model.h"

namespace csl::ccs {
namespace {

// The started steps: fixed costs and end poses, by the address of their geometry in the
// problem (so they never collide with a real task); everything else goes to `base`.
class StartedStepModel final : public CostModel {
 public:
  explicit StartedStepModel(const CostModel& base) : base_(base) {}
  void fix(const sim::TaskGeometry* task, StepCost cost) { fixed_[task] = cost; }
  [[nodiscard]] StepCost append(const Agent& agent, const sim::Pose& from,
                                const sim::TaskGeometry& task) const override {
    if (!fixed_.empty()) {
      if (const auto it = fixed_.find(&task); it != fixed_.end()) return it->second;
    }
    return base_.append(agent, from, task);
  }
  [[nodiscard]] double lower_bound(const Agent& agent, const sim::Pose& from,
                                   const sim::TaskGeometry& task) const override {
    if (!fixed_.empty()) {
      if (const auto it = fixed_.find(&task); it != fixed_.end()) return it->second.cost;
    }
    return base_.lower_bound(agent, from, task);
  }
  [[nodiscard]] double turn_radius(const Agent& agent) const override {
    return base_.turn_radius(agent);
  }

 private:
  const CostModel& base_;
  std::unordered_map<const sim::TaskGeometry*, StepCost> fixed_;
};

// Sorts before every real task id (ids of the Task_State are printable).
std::string started_id(const std::string& agent) { return std::string(1, '\x01') + agent; }

}  // namespace

Proposal propose(const SharedEpoch& epoch, const std::vector<StartState>& states,
                 const TaskBook& book, const CostModel& model, int rank,
                 const ExactFitOptions& exact, const LocalSearchOptions& options) {
  Proposal out;
  out.epoch = epoch;
  out.proposer = rank;
  std::vector<Agent> agents;
  std::vector<Task> tasks;
  for (const std::string& id : epoch->tasks) {
    if (const auto it = book.find(id); it != book.end()) tasks.push_back(Task{id, it->second});
  }
  for (std::size_t i = 0; i < epoch->members.size() && i < states.size(); ++i) {
    const StartState& s = states[i];
    if (s.started && s.closed) continue;  // takes nothing in this epoch
    agents.push_back(Agent{epoch->members[i], s.pose, s.speed, s.turn_radius});
    if (s.started) {
      sim::TaskGeometry g;  // a point at its end, so straight-line bounds from it hold
      g.points = {s.started_end.position};
      tasks.push_back(Task{started_id(epoch->members[i]), std::move(g)});
    }
  }
  Problem problem = make_problem(std::move(agents), std::move(tasks));
  // Lines and sweeps priced with their executions computed once, at the same prices
  // (local_search_prepared_model.h): improved_allocate prepares them itself only for a
  // DubinsCostModel, which the started steps' model is not, and without it a proposal
  // of 100 tasks with sweeps cost 14 times as much CPU (docs/CCS.md, "Pinned steps on
  // lines and sweeps").
  const PreparedTravelModel prepared(problem, model);
  StartedStepModel costs(prepared.active() ? static_cast<const CostModel&>(prepared) : model);
  TaskOrders prefixes(problem.agents.size());
  std::vector<bool> is_started(problem.tasks.size(), false);
  for (std::size_t a = 0; a < problem.agents.size(); ++a) {
    const std::string sid = started_id(problem.agents[a].id);
    const auto it = std::lower_bound(problem.tasks.begin(), problem.tasks.end(), sid,
                                     [](const Task& t, const std::string& v) { return t.id < v; });
    if (it == problem.tasks.end() || it->id != sid) continue;
    const auto k = static_cast<std::size_t>(it - problem.tasks.begin());
    const auto m = std::lower_bound(epoch->members.begin(), epoch->members.end(),
                                    problem.agents[a].id);
    const StartState& s = states[static_cast<std::size_t>(m - epoch->members.begin())];
    costs.fix(&it->geometry, StepCost{s.busy_seconds * problem.agents[a].speed, s.started_end});
    prefixes[a] = {static_cast<int>(k)};
    is_started[k] = true;
  }
  LocalSearchOptions search = options;
  search.seed += static_cast<std::uint32_t>(rank);
  const Allocation allocation = best_allocate(problem, costs, prefixes, exact, search);
  const Objective o = objective(allocation);
  out.makespan = o.makespan;
  out.total_cost = o.total_cost;
  for (std::size_t a = 0; a < problem.agents.size(); ++a) {
    int step = 0;
    for (const PlanStep& s : allocation.plans[a].steps) {
      if (is_started[s.task]) continue;
      out.claims.push_back(
          Claim{problem.tasks[s.task].id, problem.agents[a].id, s.completion_time, step++});
    }
  }
  return out;
}

}  // namespace csl::ccs
