#pragma once
// An allocation problem: the agents (vehicles) with their current poses and the open
// tasks, each task as its geometry in the local frame. Agents and tasks are named by
// index into these vectors; make_problem sorts both by id, so index order is id order
// and every tie-break "by agent id then task id" is a comparison of indices.
#include <string>
#include <vector>

#include "sim/geometry/pose.h"
#include "sim/geometry/task_geometry.h"

namespace csl::ccs {

struct Agent {
  std::string id;
  sim::Pose pose;            // where the agent is now (local frame)
  double speed = 20;         // m/s, > 0: completion time = metres / speed
  double turn_radius = 100;  // m, the vehicle's minimum turn radius (Dubins models)
};

struct Task {
  std::string id;
  sim::TaskGeometry geometry;
};

struct Problem {
  std::vector<Agent> agents;  // sorted by id
  std::vector<Task> tasks;    // sorted by id
};

// Sorts agents and tasks by id. Ids are expected to be unique in each vector.
Problem make_problem(std::vector<Agent> agents, std::vector<Task> tasks);

// Track tasks (loiter, patrol) never end by themselves (docs/SEMANTICS.md section 3): a
// plan that holds one is closed after it and takes no further steps.
[[nodiscard]] bool never_ends(ir::PrimitiveKind kind);

}  // namespace csl::ccs
