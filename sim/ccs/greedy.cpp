#include "sim/ccs/greedy.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace csl::ccs {
namespace {

struct Candidate {
  double time = 0;  // the agent's completion time with this task appended (or a bound)
  int task = -1;
  bool exact = false;  // time is exact (step is set), not a lower bound
  StepCost step;
};

// std heap is a max-heap: "greater" puts the least (time, task) on top.
bool heap_order(const Candidate& a, const Candidate& b) {
  if (a.time != b.time) return a.time > b.time;
  return a.task > b.task;
}

class GreedyRun {
 public:
  GreedyRun(const Problem& problem, const CostModel& model)
      : problem_(problem), model_(model), open_(problem.tasks.size(), true),
        heaps_(problem.agents.size()), remaining_(problem.tasks.size()) {
    allocation_.plans.resize(problem.agents.size());
  }

  void take_prefixes(const TaskOrders& prefixes) {
    for (std::size_t a = 0; a < prefixes.size() && a < problem_.agents.size(); ++a) {
      for (int t : prefixes[a]) {
        if (t < 0 || t >= static_cast<int>(open_.size()) || !open_[t]) continue;
        append_step(allocation_.plans[a], problem_.agents[a], t, problem_.tasks[t], model_);
        open_[t] = false;
        --remaining_;
      }
    }
  }

  Allocation run() {
    for (std::size_t a = 0; a < heaps_.size(); ++a) rebuild(a);
    while (remaining_ > 0) {
      int best_agent = -1;
      for (std::size_t a = 0; a < heaps_.size(); ++a) {
        resolve_top(a);
        if (heaps_[a].empty()) continue;
        if (best_agent < 0 || heaps_[a].front().time < heaps_[best_agent].front().time ||
            (heaps_[a].front().time == heaps_[best_agent].front().time &&
             heaps_[a].front().task < heaps_[best_agent].front().task)) {
          best_agent = static_cast<int>(a);
        }
      }
      if (best_agent < 0) break;  // every plan is closed
      const Candidate c = heaps_[best_agent].front();
      AgentPlan& plan = allocation_.plans[best_agent];
      plan.steps.push_back(PlanStep{c.task, c.step.cost, c.time, c.step.end});
      plan.closed = never_ends(problem_.tasks[c.task].geometry.kind);
      open_[c.task] = false;
      --remaining_;
      rebuild(best_agent);
    }
    return std::move(allocation_);
  }


 private:
  void rebuild(std::size_t a) {
    std::vector<Candidate>& heap = heaps_[a];
    heap.clear();
    const AgentPlan& plan = allocation_.plans[a];
    if (plan.closed) return;
    const Agent& agent = problem_.agents[a];
    const sim::Pose& from = plan.steps.empty() ? agent.pose : plan.steps.back().end;
    const double start = plan.completion_time();
    for (std::size_t t = 0; t < open_.size(); ++t) {
      if (!open_[t]) continue;
      const double bound = model_.lower_bound(agent, from, problem_.tasks[t].geometry);
      heap.push_back(Candidate{start + bound / agent.speed, static_cast<int>(t), false, {}});
    }
    std::make_heap(heap.begin(), heap.end(), heap_order);
  }

  // Pops taken tasks and replaces bounds by exact costs until the top is an exact open
  // candidate: since every bound is below its exact value, that top is the agent's best.
  void resolve_top(std::size_t a) {
    std::vector<Candidate>& heap = heaps_[a];
    const Agent& agent = problem_.agents[a];
    const AgentPlan& plan = allocation_.plans[a];
    while (!heap.empty()) {
      Candidate& top = heap.front();
      if (!open_[top.task]) {
        std::pop_heap(heap.begin(), heap.end(), heap_order);
        heap.pop_back();
        continue;
      }
      if (top.exact) return;
      const sim::Pose& from = plan.steps.empty() ? agent.pose : plan.steps.back().end;
      std::pop_heap(heap.begin(), heap.end(), heap_order);
      Candidate& c = heap.back();
      c.step = model_.append(agent, from, problem_.tasks[c.task].geometry);
      c.time = plan.completion_time() + c.step.cost / agent.speed;
      c.exact = true;
      std::push_heap(heap.begin(), heap.end(), heap_order);
    }
  }

  const Problem& problem_;
  const CostModel& model_;
  std::vector<bool> open_;
  std::vector<std::vector<Candidate>> heaps_;
  std::size_t remaining_;
  Allocation allocation_;
};

}  // namespace

Allocation greedy_allocate(const Problem& problem, const CostModel& model,
                           const TaskOrders& prefixes) {
  GreedyRun run(problem, model);
  run.take_prefixes(prefixes);
  return run.run();
}

}  // namespace csl::ccs
