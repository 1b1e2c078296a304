#pragma once
// Dubins shortest paths for a vehicle with minimum turn radius r: the six words
// LSL RSR LSR RSL RLR LRL, computed analytically; and the shortest path to a point with
// free final heading. Lengths are in metres.
#include <array>
#include <optional>

#include "sim/geometry/pose.h"

namespace csl::sim {

enum class DubinsWord { LSL, RSR, LSR, RSL, RLR, LRL };

enum class SegmentType { Left, Straight, Right };

struct DubinsPath {
  Pose start;
  double radius = 1;
  DubinsWord word = DubinsWord::LSL;
  std::array<double, 3> lengths{};  // metres of each of the three segments
  [[nodiscard]] double length() const { return lengths[0] + lengths[1] + lengths[2]; }
  // The pose after travelling `distance` metres along the path (clamped to [0, length]).
  [[nodiscard]] Pose sample(double distance) const;
};

// Shortest path over the six words; never fails for radius > 0.
DubinsPath dubins_shortest(const Pose& from, const Pose& to, double radius);
double dubins_length(const Pose& from, const Pose& to, double radius);

// A pose with the cosine and sine of its heading computed once, for callers that measure
// paths between the same poses many times (the exact allocator: every heading-grid
// state against every other). Saves about a fifth of a path length's cost.
// Make one from a Pose: the kernels trust cos_heading and sin_heading to match heading.
struct PreparedPose {
  PreparedPose() = default;
  explicit PreparedPose(const Pose& pose);
  Vec2 position = Vec2::Zero();
  double heading = 0;
  double cos_heading = 1, sin_heading = 0;
};
// dubins_shortest(...).length(), without building the path (equal to within rounding).
double dubins_length(const PreparedPose& from, const PreparedPose& to, double radius);
// The length of one given word, or nothing if that word does not exist for this pair.
std::optional<DubinsPath> dubins_word(const Pose& from, const Pose& to, double radius,
                                      DubinsWord word);

// Shortest path from a pose to a point, any final heading (turn then straight, or the
// circle-only case when the point is inside the turning circle). The end pose's heading
// is the one the vehicle arrives with.
struct PointPath {
  double length = 0;
  Pose end;
  // The path itself (added for the fleet): a turn then a straight is a word whose last
  // segment is empty (LSL or RSR); two turns are RLR or LRL with an empty last segment.
  DubinsPath path;
};
PointPath dubins_to_point(const Pose& from, const Vec2& to, double radius);
PointPath dubins_to_point(const PreparedPose& from, const Vec2& to, double radius);

}  // namespace csl::sim
