#include "experiment/workload.h"

#include <cmath>
#include <cstdio>

#include "support/uniform.h"

namespace csl::experiment {
namespace {

std::string two_digits(int n) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%02d", n);
  return buffer;
}

std::string degrees(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.8f", value);
  return buffer;
}

}  // namespace

int Workload::missions() const {
  int n = 0;
  for (const Batch& b : batches) n += static_cast<int>(b.arrivals.size());
  return n;
}

Workload generate_workload(const WorkloadOptions& options) {
  Workload w;
  w.options = options;
  Uniform u(options.seed);
  const double half = options.side / 2;
  for (int v = 0; v < options.vehicles; ++v) {
    StartVehicle s;
    s.id = "uav" + std::to_string(v + 1);
    // Named draws, x then y: the arguments of one call are evaluated in an unspecified
    // order, so drawing inside the call would make the workload depend on the compiler.
    const double x = u.between(-half, half);
    const double y = u.between(-half, half);
    s.pose.position = sim::Vec2(x, y);
    s.pose.heading = u.between(0, 2 * M_PI);
    w.vehicles.push_back(s);
  }
  const int seconds = static_cast<int>(std::floor(options.batch_seconds));
  for (int b = 0; b < options.batches; ++b) {
    Batch batch;
    batch.index = b;
    for (int s = 0; s < seconds; ++s) {
      // Four draws every second, in this order, whether or not a mission comes, so a
      // batch's missions do not shift the random stream of the seconds after it.
      const bool created = u.next() < options.probability;
      const double instant = u.next();
      const double x = u.between(-half, half);
      const double y = u.between(-half, half);
      const sim::Vec2 point(x, y);
      if (!created) continue;
      Arrival a;
      const std::string name = "b" + two_digits(b + 1) + "-" + two_digits(static_cast<int>(batch.arrivals.size()) + 1);
      a.mission = "visit-" + name;
      a.task = name;
      a.offset = s + instant;
      a.point = point;
      batch.arrivals.push_back(a);
    }
    w.batches.push_back(std::move(batch));
  }
  return w;
}

std::string mission_patch(const Arrival& arrival, const sim::LocalFrame& frame) {
  const sim::GeoPosition g = frame.to_geo(arrival.point);
  std::string s = "<?xml version=\"1.0\"?>\n<RPL>\n  <ADD_ACTION>\n    <MISSION mid=\"";
  s += arrival.mission + "\">\n      <TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\">\n";
  s += "        <POINT LAT=\"" + degrees(g.lat) + "\" LON=\"" + degrees(g.lon) + "\" />\n";
  s += "      </TRAVEL>\n    </MISSION>\n  </ADD_ACTION>\n  <ADD_ACTION>\n    <TOKEN mid=\"";
  s += arrival.mission + "\" id=\"" + arrival.task + "\" />\n  </ADD_ACTION>\n</RPL>\n";
  return s;
}

}  // namespace csl::experiment
