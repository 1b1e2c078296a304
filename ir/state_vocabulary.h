#pragma once
// The vocabulary of the state documents' records (ir/state_documents.h), written once: the
// Resource status words, what "back to todo" and "assigned" mean for a TaskRecord
// (docs/SEMANTICS.md section 3), and the ranges of a RESOURCE's numbers, which every
// reader checks (state XML files, the fleet file, CCS reports) so that no NaN or
// out-of-range position enters the state.
#include <optional>
#include <string>
#include <string_view>

#include "ir/state_documents.h"

namespace csl::ir {

std::string_view to_string(ResourceStatus s);  // "idle" "assigned"
std::optional<ResourceStatus> parse_resource_status(std::string_view s);

inline constexpr int kNoStep = -1;  // TaskRecord::step of a task without an agent

// Back in the pool: todo, no agent, no step, no cost.
void set_todo(TaskRecord& record);
// Assigned to `agent` as step `step` of its plan, at `cost` metres.
void set_assigned(TaskRecord& record, std::string agent, int step, double cost);
// Same status, agent, step and cost: what a CCS compares before reporting a change.
[[nodiscard]] bool same_allocation(const TaskRecord& a, const TaskRecord& b);

// The closed range a number of a RESOURCE must lie in; NaN is in none.
struct ValueRange {
  double low = 0;
  double high = 0;
  [[nodiscard]] bool contains(double v) const { return v >= low && v <= high; }
};
inline constexpr ValueRange kLatitudeRange{-90, 90};
inline constexpr ValueRange kLongitudeRange{-180, 180};
inline constexpr ValueRange kAltitudeRange{-1'000, 100'000};  // metres
inline constexpr ValueRange kAngleRange{-360, 360};           // pitch, roll, yaw (degrees)
inline constexpr ValueRange kVelocityRange{0, 1'000};         // m/s
inline constexpr ValueRange kLevelRange{0, 100};              // fuel, battery (percent)
inline constexpr ValueRange kTimeRange{0, 1e12};              // seconds since the run started

// The first problem with a RESOURCE's numbers or id ("RESOURCE 'uav1': lat 91 is not in
// [-90, 90]"), or nullopt. The XML reader reports the same rules at each attribute.
std::optional<std::string> resource_problem(const ResourceRecord& r);

}  // namespace csl::ir
