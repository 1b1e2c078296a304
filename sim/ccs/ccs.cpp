#include "sim/ccs/ccs.h"

#include "ir/state_vocabulary.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/problem.h"
#include "sim/geometry/primitive_geometry.h"

namespace csl::ccs {

Ccs::Ccs(sim::LocalFrame frame, std::unique_ptr<CostModel> model, CcsOptions options)
    : frame_(std::move(frame)), model_(std::move(model)), options_(options) {
  if (!model_) model_ = std::make_unique<DubinsCostModel>();
}

void Ccs::publish(const ir::TaskState& state) {
  OpenTasks open;
  for (const ir::TaskRecord& r : state.tasks) {
    if (ir::is_terminal(r.status) || !r.definition) continue;
    open[r.id] = OpenTask{r, sim::task_geometry(*r.definition, frame_)};
  }
  publish(std::move(open));
}

void Ccs::publish(OpenTasks tasks) {
  std::erase_if(tasks, [&](const auto& entry) { return done_.contains(entry.first); });
  tasks_ = std::move(tasks);
}

void Ccs::heartbeat(double now, const AgentStatus& status) {
  agents_[status.id] = KnownAgent{status, now};
}

void Ccs::leave(const std::string& agent) { drop_agent(agent); }

void Ccs::drop_agent(const std::string& agent) {
  agents_.erase(agent);
  plans_.erase(agent);
}

void Ccs::task_done(const std::string& task, double now) {
  done_.insert(task);
  const auto open = tasks_.find(task);
  updates_.done(task, open == tasks_.end() ? nullptr : &open->second.record, now);
  if (open != tasks_.end()) tasks_.erase(open);
}

void Ccs::step(double now) {
  now_ = now;
  // Timeouts: silent longer than its first step should take, times a factor, plus margin.
  std::vector<std::string> gone;
  for (const auto& [id, a] : agents_) {
    const auto p = plans_.find(id);
    const double expected =
        p == plans_.end() || p->second.empty() ? 0 : p->second.front().completion_time;
    if (now - a.last_heard > options_.timeout_factor * expected + options_.timeout_margin_seconds) {
      gone.push_back(id);
    }
  }
  for (const std::string& id : gone) drop_agent(id);

  std::vector<Agent> agents;
  for (const auto& [id, a] : agents_) {
    agents.push_back(Agent{id, a.status.pose, a.status.speed, a.status.turn_radius});
  }
  std::vector<Task> tasks;
  for (const auto& [id, t] : tasks_) tasks.push_back(Task{id, t.geometry});
  const Problem problem = make_problem(std::move(agents), std::move(tasks));  // map order kept
  std::map<std::string, int> task_index;
  for (std::size_t i = 0; i < problem.tasks.size(); ++i) task_index[problem.tasks[i].id] = static_cast<int>(i);

  TaskOrders current(problem.agents.size());
  std::vector<bool> started(problem.agents.size(), false);
  for (std::size_t a = 0; a < problem.agents.size(); ++a) {
    const std::string& id = problem.agents[a].id;
    const auto p = plans_.find(id);
    if (p == plans_.end()) continue;
    for (const PlannedStep& s : p->second) {
      if (auto it = task_index.find(s.task); it != task_index.end()) current[a].push_back(it->second);
    }
    const auto& flying = agents_.at(id).status.flying;
    started[a] = flying && !p->second.empty() && p->second.front().task == *flying &&
                 !current[a].empty() && problem.tasks[current[a].front()].id == *flying;
  }
  AllocatorKind kind = AllocatorKind::Greedy;
  if (options_.allocator == AllocatorKind::Improved) {
    std::string signature;
    for (const Agent& a : problem.agents) signature += a.id + '\n';
    signature += '\n';
    for (const Task& t : problem.tasks) signature += t.id + '\n';
    if (signature != improved_for_) {
      kind = AllocatorKind::Improved;
      improved_for_ = std::move(signature);
    }
  }
  ReplanResult result = replan(problem, *model_, current, started, options_.hysteresis, kind);
  replaced_ = result.replaced;

  plans_.clear();
  std::set<std::string> assigned;
  for (std::size_t a = 0; a < problem.agents.size(); ++a) {
    const std::string& agent = problem.agents[a].id;
    std::vector<PlannedStep>& out = plans_[agent];
    const AgentPlan& plan = result.allocation.plans[a];
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
      const PlanStep& s = plan.steps[k];
      const std::string& task = problem.tasks[s.task].id;
      out.push_back(PlannedStep{task, s.cost, s.completion_time});
      assigned.insert(task);
      ir::TaskRecord r = tasks_.at(task).record;
      ir::set_assigned(r, agent, static_cast<int>(k), s.cost);
      emit(r);
    }
  }
  for (const auto& [id, t] : tasks_) {
    if (assigned.contains(id)) continue;
    ir::TaskRecord r = t.record;
    ir::set_todo(r);
    emit(r);
  }
}

void Ccs::emit(const ir::TaskRecord& desired) {
  const auto published = tasks_.find(desired.id);
  updates_.report(desired, published == tasks_.end() ? nullptr : &published->second.record, now_);
}

const std::vector<PlannedStep>& Ccs::plan(const std::string& agent) const {
  static const std::vector<PlannedStep> kEmpty;
  const auto it = plans_.find(agent);
  return it == plans_.end() ? kEmpty : it->second;
}

std::vector<ir::TaskRecord> Ccs::take_task_updates() { return updates_.take(); }

}  // namespace csl::ccs
