#pragma once
// Test helper: fly a TaskExecutor with the vehicle model, recording every pose.
#include <vector>

#include "sim/fleet/kinematics.h"
#include "sim/fleet/task_executor.h"

namespace csl::sim::testing {

struct Flight {
  std::vector<Pose> poses;     // one per integration step, the start included
  std::vector<double> rates;   // the commanded (clamped) turn rate of each step
  double done_after = -1;      // seconds until done; -1: never
};

inline Flight fly(TaskExecutor& executor, Pose pose, const VehicleParams& params, double seconds) {
  Flight flight;
  flight.poses.push_back(pose);
  const auto steps = static_cast<long>(seconds / kIntegrationStep);
  for (long i = 0; i < steps; ++i) {
    const double rate = clamp_turn_rate(executor.update(pose), params);
    if (executor.done()) {
      flight.done_after = static_cast<double>(i) * kIntegrationStep;
      break;
    }
    flight.rates.push_back(rate);
    pose = integrate_pose(pose, params.speed, rate, kIntegrationStep);
    flight.poses.push_back(pose);
  }
  return flight;
}

inline double distance_to_track(const Vec2& p, const std::vector<Pose>& track) {
  double best = 1e300;
  for (std::size_t i = 1; i < track.size(); ++i) {
    const Vec2 a = track[i - 1].position, ab = track[i].position - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

}  // namespace csl::sim::testing
