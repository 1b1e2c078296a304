#pragma once
// Where a leg flown as DubinsCostModel flies it can arrive at a visit point (docs/CCS.md,
// "A lower bound": the fleet's arrivals), for the turning forest with
// LowerBoundOptions::fleet_arrivals (lower_bound.h). Proof in fleet_arrival.cpp.
//
// Angles are offsets off the chord (the direction from the start to the point), radians,
// counter-clockwise, compared modulo 2 pi.

namespace csl::ccs {

// Whether the point `distance` metres away lies outside both turning circles of every
// departure heading in [departure_low, departure_high] for every turn radius up to
// `radius` (then the shortest path with free final heading is a turn then a straight).
[[nodiscard]] bool fleet_departure_turns_then_straight(double departure_low, double departure_high,
                                                       double distance, double radius);

// What fleet_arrival_possible needs of a heading range (phi or delta) and of the range of
// x = delta - phi over a departure and an arrival range: exact ranges over the interval.
struct HeadingRange {
  double sin_low, sin_high, cos_high;  // of the sine, the largest cosine
};
struct TurnRange {
  double versine_low, versine_high;  // of 1 - cos x
  double sin_low, sin_high;          // of sin x
};
[[nodiscard]] HeadingRange heading_range(double low, double high);
[[nodiscard]] TurnRange turn_range(double departure_low, double departure_high, double arrival_low,
                                   double arrival_high);

// Whether the shortest path with free final heading (sim::dubins_to_point) with a turn
// radius in [least_radius, largest_radius] from a point to a visit point `distance` metres
// away can leave with its heading's offset in the departure range and arrive with it in
// the arrival range. false only when no such path exists. Where the departure range
// passes fleet_departure_turns_then_straight with largest_radius the path is a turn then
// a straight; elsewhere it may also be two turns (a looser limit).
[[nodiscard]] bool fleet_arrival_possible(double departure_low, double departure_high,
                                          double arrival_low, double arrival_high, double distance,
                                          double least_radius, double largest_radius);
// The same on the ranges' parts; `turns_then_straight`: fleet_departure_turns_then_straight
// of the departure range with largest_radius.
[[nodiscard]] bool fleet_arrival_possible(const HeadingRange& departure, const HeadingRange& arrival,
                                          const TurnRange& turn, double distance, double least_radius,
                                          double largest_radius, bool turns_then_straight);

// A lower bound of the shortest path with free final heading and turn radius `radius`
// from a point to a visit point `distance` metres away over the departure headings off the
// chord in [departure_low, departure_high] (narrower than pi): the exact least of that
// path's length over the range (less a hair for rounding) when the range passes
// fleet_departure_turns_then_straight with `radius`; otherwise, or when the range holds
// the chord's direction, `distance` (less the hair).
[[nodiscard]] double fleet_leg_least(double departure_low, double departure_high, double distance,
                                     double radius);

}  // namespace csl::ccs
