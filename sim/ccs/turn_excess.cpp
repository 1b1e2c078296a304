#include "sim/ccs/turn_excess.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/geometry/pose.h"

// Why these are lower bounds (r: the turn radius; a path: continuous heading, curvature at
// most 1 / r, so its heading turns at most s / r radians in s metres):
//   line_reach_excess: put the line at y = h, the path's heading psi(s) measured from the
//   line's normal (+y), psi(0) = phi. Its angular distance from 0 changes by at most s / r,
//   so it is at least max(0, phi - s / r), and as cos falls with the angular distance on
//   [0, pi], y'(s) = cos psi(s) <= cos max(0, phi - s / r): the turn towards the normal
//   then straight (the bound's path) is at least as high at every s, so no path reaches
//   y = h before it does. It reaches it after T = r phi + h - r sin phi (the turn climbs
//   r sin phi) when h >= r sin phi; otherwise during the turn, when sin psi = sin phi - h/r
//   (for phi > pi/2 it first drops below 0 and climbs back past psi = pi/2), T =
//   r (phi - asin(sin phi - h / r)). The excess T - h is >= 0 and grows with phi (its
//   derivative r (1 - cos phi) >= 0, or r (1 - cos phi / cos psi) >= 0 with psi <= phi for
//   phi <= pi/2 and cos phi < 0 beyond), which the bins use.
//   A leg from p to q (distance d, any headings) crosses the bisector of p q; cut it at the
//   first crossing: the part from p reaches a line d/2 ahead of p, the part to q, flown
//   backwards from q (heading reversed: the angle to the normal is the same as the forward
//   heading's to the direction p -> q), reaches the same line d/2 from q. So the leg is at
//   least d + X(its heading at p off p -> q, d/2) + X(its heading at q off p -> q, d/2),
//   one term for each end: summing the ends' terms over a route counts every metre once.
//   turn_excess_lower_bound: the legs a -> j and j -> b share j's heading theta; j's terms
//   are X(dist(theta, dir a -> j), |a j| / 2) + X(dist(theta, dir j -> b), |j b| / 2). For
//   theta in a bin, each is at least X at the bin's least angular distance (X grows with
//   it), so the least over the bins of those sums is below the least over theta.
//   turn_excess_row: the same per bin, for one leg's end at j; the leg q -> j arrives with
//   heading theta, off q -> j as theta + pi is off j -> q, so its row is the leg j -> q's
//   turned by pi (bins / 2 bins, the bins being even).

namespace csl::ccs {
namespace {

using sim::kTwoPi;

int even_bins(int headings) { return std::max(2, headings + (headings % 2)); }

}  // namespace

// row[k] = X over bin k = [k w, (k + 1) w) of the heading at j, w = 2 pi / bins, for the leg
// from j to q (its half next to j: d / 2); the leg from q to j is the row turned by pi
// (bin k + bins / 2).
void turn_excess_row(const sim::Vec2& j, const sim::Vec2& q, double radius, int bins, double* row) {
  const sim::Vec2 d = q - j;
  const double half = d.norm() / 2;
  if (half == 0) {
    std::fill(row, row + bins, 0.0);
    return;
  }
  const double w = kTwoPi / bins;
  double u = std::atan2(d.y(), d.x());
  if (u < 0) u += kTwoPi;
  const int own = std::min(bins - 1, static_cast<int>(u / w));
  const double f = std::clamp(u - own * w, 0.0, w);
  row[own] = 0;
  for (int m = 1; m < bins; ++m) {
    // The nearer of the bin's lower edge going up and its upper edge going down, less a
    // hair for rounding (a bound must not be above).
    const double distance = std::min(m * w - f, (bins - m - 1) * w + f) - 1e-12;
    row[(own + m) % bins] = line_reach_excess(std::clamp(distance, 0.0, std::numbers::pi), half, radius);
  }
}

double line_reach_excess(double off_normal, double distance, double radius) {
  if (distance <= 0 || radius <= 0 || off_normal <= 0) return 0;
  const double phi = std::min(off_normal, std::numbers::pi);
  const double s = std::sin(phi);
  if (distance >= radius * s) return std::max(0.0, radius * (phi - s));
  return std::max(0.0, radius * (phi - std::asin(std::min(1.0, s - distance / radius))) - distance);
}

double turn_excess_lower_bound(const sim::Vec2& a, const sim::Vec2& j, const sim::Vec2& b,
                               double radius, int headings) {
  const int bins = even_bins(headings);
  std::vector<double> from_a(bins), to_b(bins);
  turn_excess_row(j, a, radius, bins, from_a.data());
  turn_excess_row(j, b, radius, bins, to_b.data());
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < bins; ++k) least = std::min(least, from_a[(k + bins / 2) % bins] + to_b[k]);
  return least;
}

}  // namespace csl::ccs
