#include "ir/state_vocabulary.h"

#include "support/numbers.h"

namespace csl::ir {

std::string_view to_string(ResourceStatus s) {
  switch (s) {
    case ResourceStatus::Idle: return "idle";
    case ResourceStatus::Assigned: return "assigned";
  }
  return "idle";
}

std::optional<ResourceStatus> parse_resource_status(std::string_view s) {
  if (s == "idle") return ResourceStatus::Idle;
  if (s == "assigned") return ResourceStatus::Assigned;
  return std::nullopt;
}

void set_todo(TaskRecord& record) {
  record.status = TaskStatus::Todo;
  record.agent_id.clear();
  record.step = kNoStep;
  record.cost = 0;
}

void set_assigned(TaskRecord& record, std::string agent, int step, double cost) {
  record.status = TaskStatus::Assigned;
  record.agent_id = std::move(agent);
  record.step = step;
  record.cost = cost;
}

bool same_allocation(const TaskRecord& a, const TaskRecord& b) {
  return a.status == b.status && a.agent_id == b.agent_id && a.step == b.step && a.cost == b.cost;
}

std::optional<std::string> resource_problem(const ResourceRecord& r) {
  if (r.agent_id.empty()) return std::string("a RESOURCE has an empty agent_id");
  const std::string who = "RESOURCE '" + r.agent_id + "': ";
  const auto check = [&](std::string_view name, double value,
                         ValueRange range) -> std::optional<std::string> {
    if (range.contains(value)) return std::nullopt;
    return who + std::string(name) + " " + format_number(value) + " is not in [" +
           format_number(range.low) + ", " + format_number(range.high) + "]";
  };
  const auto check_optional = [&](std::string_view name, const std::optional<double>& value,
                                  ValueRange range) -> std::optional<std::string> {
    return value ? check(name, *value, range) : std::nullopt;
  };
  for (auto problem :
       {check("status_time", r.status_time, kTimeRange), check("lat", r.lat, kLatitudeRange),
        check("lon", r.lon, kLongitudeRange), check("alt", r.alt, kAltitudeRange),
        check_optional("pitch", r.pitch, kAngleRange), check_optional("roll", r.roll, kAngleRange),
        check_optional("yaw", r.yaw, kAngleRange),
        check_optional("velocity", r.velocity, kVelocityRange),
        check_optional("fuel_level", r.fuel_level, kLevelRange),
        check_optional("battery_level", r.battery_level, kLevelRange)}) {
    if (problem) return problem;
  }
  return std::nullopt;
}

}  // namespace csl::ir
