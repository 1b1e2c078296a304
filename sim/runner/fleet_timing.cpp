#include "sim/runner/fleet_timing.h"

#include "ir/vocabulary.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/plan.h"
#include "sim/ccs/problem.h"
#include "sim/geometry/local_frame.h"
#include "sim/geometry/primitive_geometry.h"

namespace csl::sim_runner {

std::optional<double> FleetTimingEstimator::seconds_to_finish(const runtime::CslState& state) {
  if (vehicles_.empty()) return std::nullopt;
  const sim::LocalFrame frame(vehicles_.front().position.lat, vehicles_.front().position.lon, 0);
  std::vector<ccs::Agent> agents;
  for (const VehicleSpec& v : vehicles_) {
    sim::Pose pose{frame.to_local(v.position.lat, v.position.lon),
                   sim::heading_from_yaw_degrees(v.yaw_degrees)};
    agents.push_back(ccs::Agent{v.id, pose, v.params.speed, v.params.turn_radius});
  }
  std::vector<ccs::Task> tasks;
  const ir::Net& net = state.net();
  for (std::size_t i = 0; i < state.task_count(); ++i) {
    const runtime::TaskEntry& task = state.task(ir::TaskId(static_cast<std::int32_t>(i)));
    if (ir::is_terminal(task.status)) continue;
    const ir::MissionNode& mission = net.mission(task.mission);
    if (!mission.alive || !mission.primitive) continue;
    if (mission.primitive->behavior == ir::Behavior::Track) continue;  // never ends
    tasks.push_back(ccs::Task{task.id, sim::task_geometry(*mission.primitive, frame)});
  }
  if (tasks.empty()) return 0.0;
  const ccs::Problem problem = ccs::make_problem(std::move(agents), std::move(tasks));
  const ccs::DubinsCostModel model;
  return ccs::objective(ccs::greedy_allocate(problem, model)).makespan;
}

}  // namespace csl::sim_runner
