#include "sim/geometry/local_frame.h"

#include <GeographicLib/LocalCartesian.hpp>

namespace csl::sim {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian projection;
  double lat0, lon0, alt0;
};

LocalFrame::LocalFrame(double lat0, double lon0, double alt0)
    : impl_(std::make_unique<Impl>(
          Impl{GeographicLib::LocalCartesian(lat0, lon0, alt0), lat0, lon0, alt0})) {}

LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
LocalFrame::LocalFrame(LocalFrame&&) noexcept = default;
LocalFrame& LocalFrame::operator=(LocalFrame&&) noexcept = default;

// The local frame is the east/north coordinates of GeographicLib's local cartesian
// frame for points at the origin's altitude (the up coordinate is dropped). to_geo
// inverts that exactly: it searches the up coordinate z for which the point (x, y, z)
// lies at the origin's altitude (three Newton-like steps: the local up is almost the
// ellipsoid normal, so each step gains many digits).
Vec2 LocalFrame::to_local(double lat, double lon) const {
  double x = 0, y = 0, z = 0;
  impl_->projection.Forward(lat, lon, impl_->alt0, x, y, z);
  return {x, y};
}

GeoPosition LocalFrame::to_geo(const Vec2& local, double alt) const {
  GeoPosition geo;
  double z = 0;
  double h = 0;
  for (int i = 0; i < 4; ++i) {
    impl_->projection.Reverse(local.x(), local.y(), z, geo.lat, geo.lon, h);
    z -= h - impl_->alt0;
  }
  geo.alt = alt;
  return geo;
}

GeoPosition LocalFrame::origin() const { return {impl_->lat0, impl_->lon0, impl_->alt0}; }

}  // namespace csl::sim
