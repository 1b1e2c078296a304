#include "sim/geometry/dubins.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/geometry/dubins_words.h"

namespace csl::sim {
namespace {

using dubins_detail::Normalised;

constexpr std::array<DubinsWord, 6> kWords = {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR,
                                              DubinsWord::RSL, DubinsWord::RLR, DubinsWord::LRL};

// Moves `pose` along one segment of `length` metres with turn radius `radius`.
Pose advance(const Pose& pose, SegmentType type, double length, double radius) {
  const double h = pose.heading;
  const double s = std::sin(h), c = std::cos(h);
  Pose out;
  switch (type) {
    case SegmentType::Straight:
      out.position = pose.position + length * Vec2(c, s);
      out.heading = h;
      return out;
    case SegmentType::Left: {
      const double h2 = h + length / radius;
      out.position = pose.position + radius * Vec2(std::sin(h2) - s, c - std::cos(h2));
      out.heading = normalize_angle(h2);
      return out;
    }
    case SegmentType::Right: {
      const double h2 = h - length / radius;
      out.position = pose.position + radius * Vec2(s - std::sin(h2), std::cos(h2) - c);
      out.heading = normalize_angle(h2);
      return out;
    }
  }
  return pose;
}

}  // namespace

Pose DubinsPath::sample(double distance) const {
  const auto types = dubins_detail::segments(word);
  double left = std::clamp(distance, 0.0, length());
  Pose pose = start;
  for (std::size_t i = 0; i < 3; ++i) {
    const double step = std::min(left, lengths[i]);
    if (step > 0) pose = advance(pose, types[i], step, radius);
    left -= step;
    if (left <= 0) break;
  }
  return pose;
}

std::optional<DubinsPath> dubins_word(const Pose& from, const Pose& to, double radius,
                                      DubinsWord word) {
  const Normalised n = dubins_detail::normalise(from, to, radius);
  const auto solution = dubins_detail::solve(n, word);
  if (!solution) return std::nullopt;
  DubinsPath path;
  path.start = from;
  path.start.heading = normalize_angle(from.heading);
  path.radius = radius;
  path.word = word;
  for (std::size_t i = 0; i < 3; ++i) path.lengths[i] = (*solution)[i] * radius;
  return path;
}

DubinsPath dubins_shortest(const Pose& from, const Pose& to, double radius) {
  const Normalised n = dubins_detail::normalise(from, to, radius);
  double best = std::numeric_limits<double>::infinity();
  DubinsPath path;
  path.start = from;
  path.start.heading = normalize_angle(from.heading);
  path.radius = radius;
  for (DubinsWord word : kWords) {
    const auto solution = dubins_detail::solve(n, word);
    if (!solution) continue;
    const double length = (*solution)[0] + (*solution)[1] + (*solution)[2];
    if (length < best) {
      best = length;
      path.word = word;
      for (std::size_t i = 0; i < 3; ++i) path.lengths[i] = (*solution)[i] * radius;
    }
  }
  return path;
}

}  // namespace csl::sim
