#pragma once
// Where a leg flown as DubinsCostModel flies it can arrive at a visit point (docs/CCS.md,
// "A lower bound": the fleet's arrivals), for the turning forest with
// LowerBoundOptions::fleet_arrivals (lower_bound.h). Proof in fleet_arrival.cpp.

namespace csl::ccs {

// Whether the shortest path with free final heading (sim::dubins_to_point, turn radius
// `radius`) from a point to a visit point `distance` metres away can leave with its heading
// off the chord (the direction from the start to the point) by an angle in
// [departure_low, departure_high] and arrive with its heading off the chord by one in
// [arrival_low, arrival_high] (radians, counter-clockwise, compared modulo 2 pi; each
// range narrower than pi/2). false only when no such path exists; always true when
// distance <= 2 radius (the arrival heading is then not limited here). A path with any
// radius up to `radius` is covered (the limit grows with the radius).
[[nodiscard]] bool fleet_arrival_possible(double departure_low, double departure_high,
                                          double arrival_low, double arrival_high,
                                          double distance, double radius);

// A lower bound of the shortest path with free final heading and turn radius `radius`
// from a point to a visit point `distance` metres away (> 2 radius) over the departure
// headings off the chord in [departure_low, departure_high] (radians, narrower than
// pi): the exact least of that path's length over the range (less a hair for rounding);
// `distance` when the range holds the chord's direction. Not for distance <= 2 radius.
[[nodiscard]] double fleet_leg_least(double departure_low, double departure_high, double distance,
                                     double radius);

}  // namespace csl::ccs
