#include "sim/geometry/sweep_lanes.h"

#include <algorithm>
#include <cmath>

namespace csl::sim {

Vec2 lane_direction(const std::vector<Vec2>& polygon) {
  Vec2 best = Vec2::UnitX();
  double best_length = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 edge = polygon[(i + 1) % polygon.size()] - polygon[i];
    if (edge.norm() > best_length) {
      best_length = edge.norm();
      best = edge / best_length;
    }
  }
  return best;
}

namespace {

struct Interval {
  double lo, hi;
};

// Intervals (along the lanes) where the line at cross offset c is inside the polygon.
void cross_section(const std::vector<Vec2>& polygon, const Vec2& along, const Vec2& across,
                   double c, std::vector<Interval>& out) {
  std::vector<double> crossings;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    const double ca = across.dot(a), cb = across.dot(b);
    // Half-open test, so that a vertex on the line is counted once.
    if ((ca <= c && c < cb) || (cb <= c && c < ca)) {
      const double t = (c - ca) / (cb - ca);
      crossings.push_back(along.dot(a) + t * (along.dot(b) - along.dot(a)));
    }
  }
  std::sort(crossings.begin(), crossings.end());
  for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) out.push_back({crossings[i], crossings[i + 1]});
}

// The projection onto the lane direction of the polygon's part inside the strip
// lo <= cross <= hi: the union of the projections of its boundary, which is the
// polygon's edges clipped to the strip and the two cross sections at the strip's sides.
std::vector<Interval> strip_projection(const std::vector<Vec2>& polygon, const Vec2& along,
                                       const Vec2& across, double lo, double hi) {
  std::vector<Interval> pieces;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    const double ca = across.dot(a), cb = across.dot(b);
    double t0 = 0, t1 = 1;
    if (ca == cb) {
      if (ca < lo || ca > hi) continue;
    } else {
      t0 = (lo - ca) / (cb - ca);
      t1 = (hi - ca) / (cb - ca);
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::max(t0, 0.0);
      t1 = std::min(t1, 1.0);
      if (t0 > t1) continue;
    }
    const double pa = along.dot(a), pb = along.dot(b);
    const double u0 = pa + t0 * (pb - pa), u1 = pa + t1 * (pb - pa);
    pieces.push_back({std::min(u0, u1), std::max(u0, u1)});
  }
  cross_section(polygon, along, across, lo, pieces);
  cross_section(polygon, along, across, hi, pieces);
  std::sort(pieces.begin(), pieces.end(), [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  std::vector<Interval> merged;
  for (const Interval& piece : pieces) {
    if (!merged.empty() && piece.lo <= merged.back().hi) {
      merged.back().hi = std::max(merged.back().hi, piece.hi);
    } else {
      merged.push_back(piece);
    }
  }
  return merged;
}

}  // namespace

std::vector<std::vector<Lane>> sweep_passes(const std::vector<Vec2>& polygon, double width,
                                            std::size_t max_lanes) {
  std::vector<std::vector<Lane>> passes;
  if (polygon.size() < 3 || !(width > 0) || max_lanes == 0) return passes;
  const Vec2 along = lane_direction(polygon);
  const Vec2 across(-along.y(), along.x());
  double low = across.dot(polygon[0]), high = low;
  for (const Vec2& v : polygon) {
    low = std::min(low, across.dot(v));
    high = std::max(high, across.dot(v));
  }
  const double extent = high - low;
  const double wanted = std::max(1.0, std::ceil(extent / width - 1e-9));
  const auto count = static_cast<std::size_t>(std::min(wanted, static_cast<double>(max_lanes)));
  const double spacing = extent / static_cast<double>(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double lo = low + static_cast<double>(k) * spacing;
    const double c = lo + spacing / 2;
    std::vector<Lane> pass;
    for (const Interval& i : strip_projection(polygon, along, across, lo, lo + spacing)) {
      pass.push_back({i.lo * along + c * across, i.hi * along + c * across});
    }
    if (!pass.empty()) passes.push_back(std::move(pass));
  }
  return passes;
}

double polygon_area(const std::vector<Vec2>& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(twice) / 2;
}

}  // namespace csl::sim
