#include "sim/ccs/lower_bound_graph.h"

#include <algorithm>
#include <vector>

#include "sim/geometry/dubins.h"
#include "sim/geometry/sweep_lanes.h"

namespace csl::ccs::lower_bound_internal {

TaskNodes task_nodes(const Problem& problem, const LowerBoundOptions& options) {
  const int agents = static_cast<int>(problem.agents.size());
  auto dubins = [&](const Agent& agent) { return options.turns && agent.turn_radius > 0; };
  std::vector<sim::PreparedPose> starts;
  for (const Agent& a : problem.agents) starts.emplace_back(a.pose);

  // Each node's first leg from each start (metres; computed per task below, stored per
  // node), each task's soonest completion (seconds), the total work (metres).
  Graph g;
  std::vector<std::vector<double>> first_leg;  // [node][agent]
  double soonest_latest = 0;
  double work = 0;
  for (const Task& task : problem.tasks) {
    const sim::TaskGeometry& t = task.geometry;
    if (t.points.empty() || never_ends(t.kind)) continue;
    std::vector<sim::Route> flown;
    if (t.kind != ir::PrimitiveKind::VisitPoint) flown = ways(t);
    if (flown.empty() || flown.front().waypoints.size() < 2) {
      // A visit point, or a one-point line (flown to its point with a fixed heading: the
      // free-heading path is never longer). No execution.
      const sim::Vec2 p = t.points.front();
      std::vector<double> legs(agents);
      double soonest = kInfinity;
      for (int a = 0; a < agents; ++a) {
        const Agent& agent = problem.agents[a];
        legs[a] = dubins(agent) ? sim::dubins_to_point(starts[a], p, agent.turn_radius).length
                                : (p - agent.pose.position).norm();
        soonest = std::min(soonest, legs[a] / agent.speed);
      }
      g.add(p, Role::Point, {}, t.kind == ir::PrimitiveKind::VisitPoint);
      first_leg.push_back(std::move(legs));
      soonest_latest = std::max(soonest_latest, soonest);
      continue;
    }
    // Where it can be entered and left, and its execution per agent (metres).
    std::vector<sim::Vec2> entries, exits;
    std::vector<sim::Pose> entry_poses, exit_poses;
    for (const sim::Route& r : flown) {
      entries.push_back(r.waypoints.front().position);
      exits.push_back(r.waypoints.back().position);
      entry_poses.push_back(r.waypoints.front());
      exit_poses.push_back(r.waypoints.back());
    }
    std::vector<double> entry_leg(agents, kInfinity), execution(agents, kInfinity);
    double soonest = kInfinity;
    if (options.turns) {
      // Per agent: the least over the ways of the path to the way's entry pose plus its
      // route; the executions depend only on the turn radius, so agents that share one
      // share them (computed once per radius).
      std::vector<std::pair<double, std::vector<double>>> by_radius;
      for (int a = 0; a < agents; ++a) {
        const Agent& agent = problem.agents[a];
        if (!dubins(agent)) {
          // A vehicle without a turn radius flies straight lines at least.
          double least_exec = kInfinity;
          for (const sim::Route& r : flown) least_exec = std::min(least_exec, straight_length(r));
          for (const sim::Vec2& e : entries) {
            entry_leg[a] = std::min(entry_leg[a], (e - agent.pose.position).norm());
          }
          execution[a] = least_exec;
          soonest = std::min(soonest, (entry_leg[a] + least_exec) / agent.speed);
          continue;
        }
        auto known = std::find_if(by_radius.begin(), by_radius.end(),
                                  [&](const auto& e) { return e.first == agent.turn_radius; });
        if (known == by_radius.end()) {
          std::vector<double> lengths;
          for (const sim::Route& r : flown) lengths.push_back(sim::route_length(r, agent.turn_radius));
          by_radius.emplace_back(agent.turn_radius, std::move(lengths));
          known = by_radius.end() - 1;
        }
        double complete = kInfinity;
        for (std::size_t w = 0; w < flown.size(); ++w) {
          const double approach = sim::dubins_length(
              starts[a], sim::PreparedPose(flown[w].waypoints.front()), agent.turn_radius);
          entry_leg[a] = std::min(entry_leg[a], approach);
          execution[a] = std::min(execution[a], known->second[w]);
          complete = std::min(complete, approach + known->second[w]);
        }
        soonest = std::min(soonest, complete / agent.speed);
      }
    } else {
      // Straight lines: a Dubins flight of a way is at least its straight length; the
      // point-mass model flies a line's polyline (the same) and a sweep as its area over
      // the lane width, entering and leaving it at its first vertex.
      double least_exec = kInfinity;
      for (const sim::Route& r : flown) least_exec = std::min(least_exec, straight_length(r));
      if (t.kind == ir::PrimitiveKind::SweepArea) {
        const double width = sim::sweep_width(t);
        least_exec = std::min(least_exec, width > 0 ? sim::polygon_area(t.points) / width : 0.0);
        entries.push_back(t.points.front());
        exits.push_back(t.points.front());
      }
      for (int a = 0; a < agents; ++a) {
        const Agent& agent = problem.agents[a];
        for (const sim::Vec2& e : entries) {
          entry_leg[a] = std::min(entry_leg[a], (e - agent.pose.position).norm());
        }
        execution[a] = least_exec;
        soonest = std::min(soonest, (entry_leg[a] + least_exec) / agent.speed);
      }
    }
    soonest_latest = std::max(soonest_latest, soonest);
    work += *std::min_element(execution.begin(), execution.end());
    const int entry = g.add(entries.front(), Role::Entry, {entries.begin() + 1, entries.end()});
    first_leg.push_back(std::move(entry_leg));
    const int exit = g.add(exits.front(), Role::Exit, {exits.begin() + 1, exits.end()});
    first_leg.emplace_back(agents, kInfinity);  // no route starts at an exit
    g.twin[entry] = exit;
    g.twin[exit] = entry;
    if (options.turns) {
      g.poses[entry] = std::move(entry_poses);
      g.poses[exit] = std::move(exit_poses);
    }
  }
  TaskNodes nodes;
  nodes.soonest_latest = soonest_latest;
  nodes.work = work;
  if (g.size() == 0) return nodes;
  const int n = g.size();
  g.starts = agents;
  g.first_leg.resize(static_cast<std::size_t>(agents) * n);
  for (int v = 0; v < n; ++v) {
    for (int a = 0; a < agents; ++a) g.first_leg[static_cast<std::size_t>(a) * n + v] = first_leg[v][a];
  }
  nodes.graph = std::move(g);
  return nodes;
}

double straight_length(const sim::Route& route) {
  double length = 0;
  for (std::size_t i = 1; i < route.waypoints.size(); ++i) {
    length += (route.waypoints[i].position - route.waypoints[i - 1].position).norm();
  }
  return length;
}

// The ways a travel task other than a visit point can be flown (sim::task_route): a
// line's one route, a sweep's four (its points as a line when it has no lanes).
std::vector<sim::Route> ways(const sim::TaskGeometry& task) {
  if (task.kind == ir::PrimitiveKind::SweepArea) {
    std::vector<sim::Route> routes = sim::sweep_routes(task);
    if (!routes.empty()) return routes;
  }
  return {sim::task_route(task, sim::Pose{}, 1)};  // a line's route needs no pose or radius
}

}  // namespace csl::ccs::lower_bound_internal

namespace csl::ccs {

using lower_bound_internal::kInfinity;
using lower_bound_internal::straight_length;
using lower_bound_internal::ways;

TravelTaskEnds travel_task_ends(const sim::TaskGeometry& task) {
  TravelTaskEnds ends;
  if (task.points.empty() || never_ends(task.kind)) return ends;
  if (task.kind == ir::PrimitiveKind::VisitPoint) {
    ends.entries = ends.exits = {task.points.front()};
    return ends;
  }
  ends.execution = kInfinity;
  for (const sim::Route& r : ways(task)) {
    ends.entries.push_back(r.waypoints.front().position);
    ends.exits.push_back(r.waypoints.back().position);
    ends.execution = std::min(ends.execution, straight_length(r));
  }
  if (task.kind == ir::PrimitiveKind::SweepArea) {
    const double width = sim::sweep_width(task);
    ends.execution = std::min(ends.execution, width > 0 ? sim::polygon_area(task.points) / width : 0.0);
    ends.entries.push_back(task.points.front());
    ends.exits.push_back(task.points.front());
  }
  ends.execution *= 1 - 1e-9;
  return ends;
}

}  // namespace csl::ccs
