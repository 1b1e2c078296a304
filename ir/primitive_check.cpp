#include "ir/primitive_check.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "ir/checker_messages.h"
#include "support/numbers.h"

namespace csl::ir {
namespace {

struct P {
  double x;  // lon
  double y;  // lat
};

double cross(P o, P a, P b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Tolerance for "collinear" and "zero area", in squared degrees (about 1 cm^2 scale).
constexpr double kEps = 1e-18;

int sign(double v) { return v > kEps ? 1 : (v < -kEps ? -1 : 0); }

bool on_segment(P a, P b, P p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Do closed segments ab and cd share a point?
bool segments_meet(P a, P b, P c, P d) {
  int d1 = sign(cross(c, d, a));
  int d2 = sign(cross(c, d, b));
  int d3 = sign(cross(a, b, c));
  int d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  if (d1 == 0 && on_segment(c, d, a)) return true;
  if (d2 == 0 && on_segment(c, d, b)) return true;
  if (d3 == 0 && on_segment(a, b, c)) return true;
  if (d4 == 0 && on_segment(a, b, d)) return true;
  return false;
}

void check_polygon(const ast::Primitive& prim, const std::string& where, const Words& words,
                   Diagnostics& diags, bool& ok) {
  auto point_name = [&](std::size_t i) { return words.point(i); };
  const auto& pts = prim.points;
  std::size_t n = pts.size();
  std::vector<P> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = P{pts[i].lon, pts[i].lat};
  bool repeated = false;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = (i + 1) % n;
    if (p[i].x == p[j].x && p[i].y == p[j].y) {
      repeated = true;
      ok = false;
      if (j == 0) {
        diags.error(pts[i].location, where + ": the last " + words.either("POINT", "point") +
                                         " repeats the first; a polygon is closed implicitly, do not "
                                         "repeat its first point");
      } else {
        diags.error(pts[j].location, where + ": " + point_name(j) + " repeats " + point_name(i) +
                                         "; a polygon needs distinct consecutive points");
      }
    }
  }
  if (repeated) return;  // the remaining tests assume distinct neighbours
  // Edge i joins point i and i+1. Non-adjacent edges must not meet.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) {
        ok = false;
        diags.error(pts[j].location,
                    where + ": the polygon is not simple: the edge from " + point_name(i) +
                        " to " + point_name((i + 1) % n) + " meets the edge from " +
                        point_name(j) + " to " + point_name((j + 1) % n));
        return;  // one crossing is enough to explain the problem
      }
    }
  }
  // All points on one line: one error says it all, not one per collinear point. Checked
  // after crossings, because a bow tie's signed area cancels to zero too.
  double area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = (i + 1) % n;
    area2 += p[i].x * p[j].y - p[j].x * p[i].y;
  }
  if (std::fabs(area2) <= kEps) {
    ok = false;
    diags.error(prim.location, where + ": the polygon has zero area: all its points are on one line");
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = (i + 1) % n;
    std::size_t k = (i + 2) % n;
    if (sign(cross(p[i], p[j], p[k])) == 0) {
      ok = false;
      diags.error(pts[j].location, where + ": " + point_name(j) + " is collinear with its "
                                       "neighbours " + point_name(i) + " and " + point_name(k) +
                                       "; remove it or move it off the line");
    }
  }
}

}  // namespace

namespace {

// True when check_primitive has nothing to report about a point or line primitive (the
// conditions below, without building any message).
bool plainly_fine(const ast::Primitive& prim) {
  if (prim.dimension != 0 && prim.dimension != 1) return false;  // polygons: the full check
  if (prim.reference != "INERTIAL") return false;
  if ((prim.radius && !(*prim.radius > 0)) || (prim.width && !(*prim.width > 0))) return false;
  std::size_t n = prim.points.size();
  if (prim.dimension == 0 ? n != 1 : n < static_cast<std::size_t>(min_points(prim.dimension))) return false;
  for (const ast::Point& pt : prim.points) {
    if (!(pt.lat >= -90 && pt.lat <= 90) || !(pt.lon >= -180 && pt.lon <= 180)) return false;
  }
  return true;
}

}  // namespace

double sweep_lane_count(const ast::Primitive& prim) {
  if (prim.kind() != PrimitiveKind::SweepArea || prim.points.size() < 3) return 0;
  // Metres per degree on the WGS84 ellipsoid's mean radius; the simulator's local frame
  // (GeographicLib) differs by well under 1 % at the scale of a sweep.
  constexpr double kMetresPerDegree = 6'371'008.8 * std::numbers::pi / 180;
  const ast::Point& origin = prim.points.front();
  const double east = kMetresPerDegree * std::cos(origin.lat * std::numbers::pi / 180);
  std::vector<P> m;
  for (const ast::Point& pt : prim.points) {
    m.push_back(P{(pt.lon - origin.lon) * east, (pt.lat - origin.lat) * kMetresPerDegree});
  }
  // Across the longest edge, as sim/geometry/sweep_lanes.cpp does.
  P along{1, 0};
  double longest = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const P& a = m[i];
    const P& b = m[(i + 1) % m.size()];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length > longest) {
      longest = length;
      along = P{(b.x - a.x) / length, (b.y - a.y) / length};
    }
  }
  double low = 0, high = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double across = -along.y * m[i].x + along.x * m[i].y;
    low = i == 0 ? across : std::min(low, across);
    high = i == 0 ? across : std::max(high, across);
  }
  const double width = prim.width.value_or(kDefaultSweepWidth);
  return std::max(1.0, std::ceil((high - low) / width - 1e-9));
}

bool check_primitive(const ast::Primitive& prim, std::string_view owner, Diagnostics& diags,
                     ast::Syntax syntax, const PrimitiveLimits& limits) {
  if (plainly_fine(prim)) return true;
  bool ok = true;
  const Words words(syntax);
  // XML: "TRAVEL of mission '7'"; text: "mission '7'" (its one primitive is named below).
  std::string where = (words.text() ? std::string() : std::string(to_string(prim.behavior)) + " of ") +
                      "mission '" + std::string(owner) + "'";
  if (prim.dimension < 0 || prim.dimension > 2) {
    diags.error(prim.location, where + words.either(": DIMENSION", ": the primitive's dimension") +
                                   " must be 0, 1 or 2, not " + std::to_string(prim.dimension));
    return false;
  }
  if (prim.reference != "INERTIAL") {
    ok = false;
    diags.error(prim.location, where + words.either(": REFERENCE", ": reference") +
                                   " must be INERTIAL, not '" + prim.reference + "'");
  }
  if (prim.radius && !(*prim.radius > 0)) {
    ok = false;
    diags.error(prim.location, where + words.either(": RADIUS", ": radius") +
                                   " must be positive (metres), not " + format_number(*prim.radius));
  }
  if (prim.width && !(*prim.width > 0)) {
    ok = false;
    diags.error(prim.location, where + words.either(": WIDTH", ": width") +
                                   " must be positive (metres), not " + format_number(*prim.width));
  }
  std::size_t n = prim.points.size();
  std::string kind(to_string(prim.kind()));
  bool count_ok = true;
  // XML: "a visit line (DIMENSION 1) needs at least 2 POINTs"; text: "a visit line needs
  // at least 2 points" (the text names the primitive by its kind only).
  const std::string dimension = words.text() ? "" : " (DIMENSION " + std::to_string(prim.dimension) + ")";
  if (prim.at_signal) {
    // Placed at a signal (ir/signal_names.h checks its name, dimension and points).
    count_ok = prim.dimension == 0 && n == 0;
  } else if (prim.dimension == 0 && n != 1) {
    count_ok = false;
    diags.error(prim.location, where + ": a " + kind + dimension + " has exactly 1 " +
                                   words.either("POINT", "point") + ", not " + std::to_string(n));
  } else if (prim.dimension > 0 && n < static_cast<std::size_t>(min_points(prim.dimension))) {
    count_ok = false;
    diags.error(prim.location, where + ": a " + kind + dimension + " needs at least " +
                                   std::to_string(min_points(prim.dimension)) +
                                   words.either(" POINTs", " points") + ", not " + std::to_string(n));
  }
  ok = ok && count_ok;
  bool ranges_ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    const ast::Point& pt = prim.points[i];
    if (!(pt.lat >= -90 && pt.lat <= 90)) {
      ranges_ok = false;
      diags.error(pt.location, where + ": " + words.point(i) + words.either(" has LAT ", " has latitude ") +
                                   format_number(pt.lat) + "; latitude must be in [-90, 90]");
    }
    if (!(pt.lon >= -180 && pt.lon <= 180)) {
      ranges_ok = false;
      diags.error(pt.location, where + ": " + words.point(i) + words.either(" has LON ", " has longitude ") +
                                   format_number(pt.lon) + "; longitude must be in [-180, 180]");
    }
  }
  ok = ok && ranges_ok;
  if (prim.dimension == 2 && count_ok && ranges_ok) check_polygon(prim, where, words, diags, ok);
  if (ok && prim.kind() == PrimitiveKind::SweepArea && (!prim.width || *prim.width > 0)) {
    const double lanes = sweep_lane_count(prim);
    if (lanes > static_cast<double>(limits.max_sweep_lanes)) {
      ok = false;
      diags.error(prim.location,
                  where + ": a sweep area this wide at " + words.either("WIDTH ", "width ") +
                      format_number(prim.width.value_or(kDefaultSweepWidth)) + " m takes " +
                      format_number(lanes) + " lanes, more than the limit of " +
                      std::to_string(limits.max_sweep_lanes) +
                      words.either("; give a larger WIDTH or split the area", "; give a larger width or split the area"));
    }
  }
  return ok;
}

}  // namespace csl::ir
