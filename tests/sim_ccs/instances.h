#pragma once
// For the CCS tests: random problems (visit points in a square, agents with random poses)
// and a model's prices under another type (PricesOf).
#include <limits>
#include <random>
#include <string>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"

namespace csl::ccs::testing {

// `Model`'s prices under another type, with CostModel's default turn radius (the agent's):
// what a search does only for the real type (preparing a DubinsCostModel's lines and
// sweeps, a point mass counting as having no turns) it does not do through this one.
template <class Model>
class PricesOf final : public CostModel {
 public:
  [[nodiscard]] StepCost append(const Agent& agent, const sim::Pose& from,
                                const sim::TaskGeometry& task) const override {
    return model_.append(agent, from, task);
  }
  [[nodiscard]] double lower_bound(const Agent& agent, const sim::Pose& from,
                                   const sim::TaskGeometry& task) const override {
    return model_.lower_bound(agent, from, task);
  }

 private:
  Model model_;
};

inline std::string numbered(char prefix, int i) {
  std::string s(1, prefix);
  if (i < 100) s += '0';
  if (i < 10) s += '0';
  return s + std::to_string(i);
}

inline sim::TaskGeometry visit(double x, double y) {
  sim::TaskGeometry g;
  g.kind = ir::PrimitiveKind::VisitPoint;
  g.points = {sim::Vec2(x, y)};
  return g;
}

inline Problem random_problem(int agents, int tasks, unsigned seed, double side = 10000) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0, side);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  std::vector<Agent> as;
  for (int i = 0; i < agents; ++i) {
    as.push_back(Agent{numbered('a', i), sim::Pose{sim::Vec2(coord(rng), coord(rng)), angle(rng)},
                       20, 150});
  }
  std::vector<Task> ts;
  for (int i = 0; i < tasks; ++i) ts.push_back(Task{numbered('t', i), visit(coord(rng), coord(rng))});
  return make_problem(std::move(as), std::move(ts));
}

// The greedy as the contract states it, O(A * T^2) with no incremental structure.
inline Allocation naive_greedy(const Problem& p, const CostModel& model) {
  Allocation a;
  a.plans.resize(p.agents.size());
  std::vector<bool> open(p.tasks.size(), true);
  for (std::size_t round = 0; round < p.tasks.size(); ++round) {
    double best = std::numeric_limits<double>::infinity();
    int ba = -1, bt = -1;
    for (std::size_t i = 0; i < p.agents.size(); ++i) {
      if (a.plans[i].closed) continue;
      const sim::Pose& from = a.plans[i].steps.empty() ? p.agents[i].pose : a.plans[i].steps.back().end;
      for (std::size_t t = 0; t < p.tasks.size(); ++t) {
        if (!open[t]) continue;
        const double time = a.plans[i].completion_time() +
                            model.append(p.agents[i], from, p.tasks[t].geometry).cost / p.agents[i].speed;
        if (time < best) {
          best = time;
          ba = static_cast<int>(i);
          bt = static_cast<int>(t);
        }
      }
    }
    if (ba < 0) break;
    append_step(a.plans[ba], p.agents[ba], bt, p.tasks[bt], model);
    open[bt] = false;
  }
  return a;
}

}  // namespace csl::ccs::testing
