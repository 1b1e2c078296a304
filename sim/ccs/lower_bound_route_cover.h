#pragma once
// The route cover's points and prize tables (lower_bound.h; the proof in
// lower_bound_route_cover.cpp), shared by its parts: lower_bound_route_cover.cpp (the
// points, the prizes' steps, the bound), lower_bound_cover_straight.cpp (straight legs)
// and lower_bound_cover_turning.cpp (the turn at each point priced). Internal.
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/ccs/lower_bound_graph.h"

namespace csl::ccs::lower_bound_internal {

// The kept visit points (each at least a bucket from the others) and their legs to their
// nearest, in buckets rounded down.
struct CoverGraph {
  double bucket = 0;                  // metres
  std::vector<int> node;              // each kept point's node in the Graph
  int neighbours = 0;
  std::vector<std::int32_t> near_to;  // [j * neighbours + i]: j's i-th nearest kept point
  std::vector<double> near_metres;    // its straight leg, ascending in i
  std::vector<std::int32_t> near_w;   // in buckets
  // The straight leg to the nearest beyond them, in buckets (int32 max: none beyond).
  std::vector<std::int32_t> far_w;
  [[nodiscard]] int size() const { return static_cast<int>(node.size()); }
  [[nodiscard]] std::int32_t buckets(double metres) const;
};
[[nodiscard]] CoverGraph cover_graph(const Graph& g, double bucket, int neighbours);

// Where a route's next leg goes: a point (its slot among the nearest), beyond the nearest,
// or nowhere.
constexpr std::int8_t kEnd = -2;
constexpr std::int8_t kFar = -1;

// For every budget m (rows, buckets) and point j, the most a route that starts at j
// collects under the prizes u (relaxed as lower_bound_route_cover.cpp says), and the
// points of the best such route (each as often as it passes it).
class PrizeTable {
 public:
  virtual ~PrizeTable() = default;
  virtual void fill(const std::vector<double>& u) = 0;
  [[nodiscard]] virtual double most(int m, int j) const = 0;
  virtual void route(int m, int j, std::vector<int>& cover) const = 0;
  [[nodiscard]] virtual int rows() const = 0;
};

// Straight legs (2-cycles eliminated).
[[nodiscard]] std::unique_ptr<PrizeTable> straight_table(const CoverGraph& c, int rows);
// Straight legs, and the turn at every point a route reaches from one of its `turning`
// nearest and leaves to one of its nearest (turn_excess_lower_bound with `radius` and
// `headings` bins: both legs' halves next to it); a route's first and last points and
// points reached otherwise turn for nothing.
[[nodiscard]] std::unique_ptr<PrizeTable> turning_table(const Graph& g, const CoverGraph& c,
                                                        int rows, int turning, double radius,
                                                        int headings);

}  // namespace csl::ccs::lower_bound_internal
