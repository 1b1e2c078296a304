#include "sim/ccs/exact_dubins.h"

#include <cmath>

#include "sim/ccs/route_dp.h"
#include "sim/geometry/dubins.h"

namespace csl::ccs {

std::optional<Allocation> exact_dubins(const Problem& problem, int headings) {
  const int n = static_cast<int>(problem.tasks.size());
  if (n > kExactMaxTasks || headings < 1) return std::nullopt;
  for (const Task& t : problem.tasks) {
    if (t.geometry.kind != ir::PrimitiveKind::VisitPoint || t.geometry.points.empty()) {
      return std::nullopt;
    }
  }
  const int h = headings;
  const int nh = n * h;
  std::vector<sim::Pose> states(nh);
  for (int s = 0; s < nh; ++s) {
    states[s] = sim::Pose{problem.tasks[s / h].geometry.points.front(), 2 * M_PI * (s % h) / h};
  }
  // Every state is measured against every other: their headings' trigonometry once.
  const std::vector<sim::PreparedPose> prepared(states.begin(), states.end());
  std::vector<detail::SubsetRoutes> routes;
  std::vector<double> speeds;
  for (const Agent& agent : problem.agents) {
    const double r = agent.turn_radius;
    detail::RouteCosts c;
    c.tasks = n;
    c.states_per_task = h;
    c.start.resize(nh);
    c.start_final.resize(n);
    c.leg.resize(static_cast<std::size_t>(nh) * nh);
    c.leg_final.resize(static_cast<std::size_t>(nh) * n);
    const sim::PreparedPose start(agent.pose);
    for (int s = 0; s < nh; ++s) c.start[s] = sim::dubins_length(start, prepared[s], r);
    for (int j = 0; j < n; ++j) {
      c.start_final[j] = sim::dubins_to_point(start, states[j * h].position, r).length;
    }
    for (int s = 0; s < nh; ++s) {
      for (int t = 0; t < nh; ++t) {
        c.leg[static_cast<std::size_t>(s) * nh + t] =
            s / h == t / h ? 0 : sim::dubins_length(prepared[s], prepared[t], r);
      }
      for (int j = 0; j < n; ++j) {
        c.leg_final[static_cast<std::size_t>(s) * n + j] =
            sim::dubins_to_point(prepared[s], states[j * h].position, r).length;
      }
    }
    routes.emplace_back(c);
    speeds.push_back(agent.speed);
  }
  const std::vector<unsigned> subsets = detail::best_partition(routes, speeds, n);
  Allocation out;
  out.plans.resize(problem.agents.size());
  for (std::size_t a = 0; a < subsets.size(); ++a) {
    const Agent& agent = problem.agents[a];
    AgentPlan& plan = out.plans[a];
    sim::Pose at = agent.pose;
    for (const auto& [task, state] : routes[a].route(subsets[a])) {
      PlanStep step;
      step.task = task;
      if (state >= 0) {
        step.cost = sim::dubins_length(at, states[state], agent.turn_radius);
        step.end = states[state];
      } else {
        const sim::PointPath p =
            sim::dubins_to_point(at, problem.tasks[task].geometry.points.front(), agent.turn_radius);
        step.cost = p.length;
        step.end = p.end;
      }
      step.completion_time = plan.completion_time() + step.cost / agent.speed;
      plan.steps.push_back(step);
      at = step.end;
    }
  }
  return out;
}

}  // namespace csl::ccs
