#pragma once
// Latitude/longitude <-> a local east-north frame around an origin, by GeographicLib's
// LocalCartesian (not by hand). One frame per run, chosen at the fleet's first position
// or the first mission point.
#include <memory>

#include "sim/geometry/pose.h"

namespace csl::sim {

struct GeoPosition {
  double lat = 0;  // degrees
  double lon = 0;  // degrees
  double alt = 0;  // metres
};

class LocalFrame {
 public:
  LocalFrame(double lat0, double lon0, double alt0 = 0);
  ~LocalFrame();
  LocalFrame(const LocalFrame&);
  LocalFrame& operator=(const LocalFrame&);
  LocalFrame(LocalFrame&&) noexcept;
  LocalFrame& operator=(LocalFrame&&) noexcept;

  [[nodiscard]] Vec2 to_local(double lat, double lon) const;  // metres east, north
  [[nodiscard]] GeoPosition to_geo(const Vec2& local, double alt = 0) const;
  [[nodiscard]] GeoPosition origin() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // keeps GeographicLib out of this header
};

}  // namespace csl::sim
