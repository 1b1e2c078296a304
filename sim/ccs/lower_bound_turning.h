#pragma once
// The turning forest's heading bins, multipliers and end terms (lower_bound.h; the proof
// in lower_bound_turning.cpp), shared by its steps: lower_bound_turning.cpp (the forest
// and its steps for any curvature-bounded flight) and lower_bound_arrivals.cpp (the legs
// with the fleet's arrival headings, LowerBoundOptions::fleet_arrivals). Internal.
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/ccs/lower_bound_graph.h"

namespace csl::ccs::lower_bound_internal {

// Radians: a heading bin's range widened for the headings' rounding.
inline constexpr double kWiden = 1e-9;

// The points' heading bins and nearest ends, fixed over the steps. Ids of a point's
// neighbours: nodes, n + a for agent a's start; slots: [j * near + e] for point j's e-th
// nearest.
struct TurningEnds {
  int n = 0, agents = 0, bins = 0, half = 0;
  int near = 0;           // neighbours priced per bin at each point
  bool all_near = false;  // every other point and start is among each point's nearest
  std::vector<int> point_nodes;  // point j's node
  std::vector<int> point_index;  // a node's point, -1 for an entry or exit
  std::vector<int> neighbours;   // [slot]: the neighbour's id
  std::vector<double> rows;      // [slot * bins + b]: turn_excess_row of the slot's leg at j
  // [slot]: the slot of j among that neighbour's nearest (a point's), -1 if not there.
  std::vector<int> reverse;
  std::vector<int> start_slot;   // [j * agents + a]: the slot of start a at j, or -1
  [[nodiscard]] int points() const { return static_cast<int>(point_nodes.size()); }
  [[nodiscard]] std::size_t slot(int j, int e) const { return static_cast<std::size_t>(j) * near + e; }
};

// The antisymmetric multipliers: lambda_j(k) for k < half stored, lambda_j(k + half) =
// -lambda_j(k).
struct Multipliers {
  int half = 0;
  std::vector<double> stored;  // [j * half + k]
  [[nodiscard]] double at(int j, int k) const {
    return k < half ? stored[static_cast<std::size_t>(j) * half + k]
                    : -stored[static_cast<std::size_t>(j) * half + k - half];
  }
};

// Each point end's term under the multipliers, and the bins that reach it.
struct EndTerms {
  std::vector<double> end;     // [slot]: min over the bins of row + lambda
  std::vector<int> choice;     // [slot]: that bin
  std::vector<double> lowest;  // [j]: lambda_j's least (the term of an end beyond the nearest)
  std::vector<int> lowest_bin; // [j]: its bin
  std::vector<double> floor;   // [node or n + a]: max(0, F_j) at point j's node, else 0
};

// A float below d (float rounding is within 6e-8 of it; the infinite stays infinite).
inline float below(double d) {
  return d == kInfinity ? std::numeric_limits<float>::infinity() : static_cast<float>(d - 1e-6 * std::abs(d));
}

// The legs with the fleet's arrival headings (lower_bound_arrivals.cpp): for each point
// and nearest point, the row at the far end and, per orientation and departure bin, the
// arrival bins its leg can have; per start and point, the bins of the arrival heading.
struct FleetArrivals {
  std::vector<double> far_rows;  // [slot * bins + b]: turn_excess_row at the neighbour, to j
  // [(slot * 2 + o) * bins + k]: orientation o = 0 from j to the neighbour, 1 back; for a
  // departure bin k at the leaving end, the arrival end's bins first, ..., first + count - 1
  // (mod bins); count = bins where the arrival is not limited.
  std::vector<std::int16_t> first, count;
  // [(slot * 2 + o) * bins + k]: where limited, the least leg over departure bin k
  // (fleet_leg_least) less the straight line; 0 elsewhere.
  std::vector<double> departure_excess;
  std::vector<std::int16_t> start_bins;  // [(a * points + j) * 2 + i]: up to 2 bins, -1 none
};

// excess[k]: the least over departure heading bin k's headings (bins of 2 pi / bins from
// heading 0, widened) of the leg's fleet_leg_least with `radius`, less the straight line
// (0 where it does not apply).
void leg_excess(const sim::Vec2& from, const sim::Vec2& to, double radius, int bins, double* excess);

// For the leg from `from` to `to` (`to` a visit point), for each departure bin k the
// arrival end's bins (the arrival heading's bin + bins / 2) that fleet_arrival_possible
// allows with the fleet's radii [least, largest], as the shortest circular range
// first[k], ..., first[k] + count[k] - 1 holding them all.
void limit_arrivals(const sim::Vec2& from, const sim::Vec2& to, double least, double largest, int bins,
                    std::int16_t* first, std::int16_t* count);

// `radius`: the fleet's least turn radius (the rows'); the arrivals are limited with the
// fleet's radii from it to its largest, on the legs from each point to its
// `limited_nearest` nearest (the others' ends apart, as without the option).
[[nodiscard]] FleetArrivals fleet_arrivals(const Graph& g, const TurningEnds& t, const Problem& problem,
                                           double radius, int limited_nearest);

// The legs and first legs under the multipliers with the fleet's arrivals (in place of
// price_turning_legs); bin_at[u * n + v]: the bin the price of leg {u, v} takes at u (for
// the subgradient), first_bin[a * n + v] the bin a first leg takes at v (-1: none).
void price_fleet_legs(const TurningEnds& t, const FleetArrivals& f, const Multipliers& lambda,
                      const EndTerms& terms, const std::vector<double>& base,
                      const std::vector<double>& dubins_first, const std::vector<double>& start_half,
                      std::vector<double>& offset, Graph& g, std::vector<std::int16_t>& bin_at,
                      std::vector<int>& first_bin);

// The multipliers' subgradient (into grad) from the bins the tree's legs take at its
// points (bin_at, first_bin from price_fleet_legs): per point, the ends choosing each bin
// less those choosing its opposite.
void fleet_subgradient(const TurningEnds& t, const std::vector<std::int16_t>& bin_at,
                       const std::vector<int>& first_bin, const std::vector<int>& parents,
                       std::vector<double>& grad);

}  // namespace csl::ccs::lower_bound_internal
