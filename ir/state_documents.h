#pragma once
// The CSL state documents (docs/SEMANTICS.md section 1, "State documents"): the records
// of Task_State, Resource_State and Token_State as plain data. The runtime owns the live
// state; these are what crosses a boundary (files in --out, the CCS, later DDS and the
// web server). Times are seconds since the run started.
#include <optional>
#include <string>
#include <vector>

#include "ir/ast.h"
#include "ir/vocabulary.h"

namespace csl::ir {

// One TASK of a Task_State.
struct TaskRecord {
  std::string id;
  std::string mission;  // mid
  double creation_time = 0;
  TaskStatus status = TaskStatus::Todo;
  double status_time = 0;
  std::string agent_id;  // empty: none
  int step = -1;         // position in the agent's plan; -1: none
  double cost = 0;       // cost (metres of Dubins path) of this step
  // The task's behaviour: the primitive of its mission when the record was sent, so
  // that a vehicle can execute the task from the Task_State alone (the paper: the
  // Task_State "contains the definitions and execution information for the tasks").
  // Written as an optional TRAVEL/TRACK child of TASK; absent for tasks of deleted
  // missions and in documents that leave it out.
  std::optional<ast::Primitive> definition;
};

struct TaskState {
  std::string agent_id;  // who sent it ("publisher" for the engine)
  double send_time = 0;
  std::vector<TaskRecord> tasks;
};

enum class ResourceStatus { Idle, Assigned };

// One RESOURCE of a Resource_State, exactly the paper's attributes.
struct ResourceRecord {
  std::string agent_id;
  std::optional<std::string> task_id;
  ResourceStatus status = ResourceStatus::Idle;
  double status_time = 0;
  double lat = 0;
  double lon = 0;
  double alt = 0;
  std::optional<double> pitch, roll, yaw;  // degrees; yaw is the heading, clockwise from north
  std::optional<double> velocity;          // m/s
  std::optional<double> fuel_level, battery_level;
  std::optional<std::string> error_message;
};

struct ResourceState {
  std::string agent_id;
  double send_time = 0;
  std::vector<ResourceRecord> resources;
};

struct TokenRecord {
  std::string mission;  // mid
  std::string task;     // the task the token belongs to
};

struct TokenState {
  std::vector<TokenRecord> tokens;
};

}  // namespace csl::ir
