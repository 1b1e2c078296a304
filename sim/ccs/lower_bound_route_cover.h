#pragma once
// The route cover's points and prize tables (lower_bound.h; the proof in
// lower_bound_route_cover.cpp), shared by its parts: lower_bound_route_cover.cpp (the
// points, the prizes' steps, the bound), lower_bound_cover_straight.cpp (straight legs),
// lower_bound_cover_turning.cpp (the turn at each point priced) and
// lower_bound_cover_master.cpp (the routes found, for column generation). Internal.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "sim/ccs/lower_bound_graph.h"
#include "sim/ccs/problem.h"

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
  // A route's memory at a point j (ng-routes: Baldacci, Mingozzi and Roberti 2011): the
  // points among j's memory - 1 nearest that it passed since it last left their
  // neighbourhood, as a mask (bit b: j's b-th nearest; j itself is always in it). A route
  // cannot go to a point in its memory, so it passes no point twice within a few legs.
  int memory = 1;
  // [slot(j, e) * masks() + mask]: the memory at j's e-th nearest after the leg from j
  // with `mask`, or -1 if that point is in it.
  std::vector<std::int16_t> remembered;
  // [slot(j, e)]: the memory after that leg if it is the same for every mask (none of
  // j's memory - 1 nearest is that point or among its memory - 1 nearest), else -1. The
  // tables take such a leg once for all masks.
  std::vector<std::int16_t> same_after;
  [[nodiscard]] int size() const { return static_cast<int>(node.size()); }
  [[nodiscard]] int masks() const { return 1 << (memory - 1); }
  [[nodiscard]] std::size_t slot(int j, int e) const { return static_cast<std::size_t>(j) * neighbours + e; }
  [[nodiscard]] std::int16_t after(int j, int e, int mask) const {
    return remembered[slot(j, e) * masks() + mask];
  }
  [[nodiscard]] std::int32_t buckets(double metres) const;
};
// `memory`: 1 to kMostMemory (clamped, and to the neighbours + 1).
constexpr int kMostMemory = 9;
constexpr int kMostMasks = 1 << (kMostMemory - 1);
[[nodiscard]] CoverGraph cover_graph(const Graph& g, double bucket, int neighbours, int memory);

// A float at least v (the tables keep their values as floats rounded up: never below the
// most they stand for).
inline float float_at_least(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

// Where a route's next leg goes: a point (its slot among the nearest), beyond the nearest,
// or nowhere.
constexpr std::int8_t kEnd = -2;
constexpr std::int8_t kFar = -1;

// The tables' inner step: the best way on from one state per mask of the route's memory,
// and its next step. The masks are innermost in the tables (the states of one point at
// one budget lie together, so one read of them serves every mask), and a leg whose memory
// after does not depend on the mask counts once for all masks until finish().
class BestPerMask {
 public:
  explicit BestPerMask(const CoverGraph& c) : c_(c), masks_(c.masks()) {}

  // Every mask at `value` (0: ending here collects nothing more) with next step `none`.
  void start(std::int8_t none, float value = 0) {
    std::fill_n(best_.begin(), masks_, value);
    std::fill_n(next_.begin(), masks_, none);
    same_ = 0;
    same_next_ = none;
  }
  void set(int mask, float value) { best_[mask] = value; }
  // The leg from j to its e-th nearest, `values` that point's states at the budget left.
  void offer(const float* values, int j, int e) {
    const auto step = static_cast<std::int8_t>(e);
    if (const int after = c_.same_after[c_.slot(j, e)]; after >= 0) {
      offer_every_mask(values[after], step);
      return;
    }
    const std::int16_t* after = &c_.remembered[c_.slot(j, e) * masks_];
    for (int mask = 0; mask < masks_; ++mask) {
      if (after[mask] < 0) continue;  // in the memory
      if (values[after[mask]] > best_[mask]) best_[mask] = values[after[mask]], next_[mask] = step;
    }
  }
  void offer_every_mask(float value, std::int8_t step) {
    if (value > same_) same_ = value, same_next_ = step;
  }
  void finish() {
    for (int mask = 0; mask < masks_; ++mask) {
      if (same_ > best_[mask]) best_[mask] = same_, next_[mask] = same_next_;
    }
  }
  [[nodiscard]] float best(int mask) const { return best_[mask]; }
  [[nodiscard]] std::int8_t next(int mask) const { return next_[mask]; }

 private:
  const CoverGraph& c_;
  int masks_;
  std::array<float, kMostMasks> best_{};
  std::array<std::int8_t, kMostMasks> next_{};
  float same_ = 0;
  std::int8_t same_next_ = kEnd;
};

// The heading bins (bins of 2 pi / bins from heading 0) at `at` that a leg from `from`
// flown as DubinsCostModel flies it can arrive in with turn radius at most `largest`:
// those within asin(2 largest / d) of its chord (a bin's centre within that plus half a
// bin; fleet_arrival.cpp, the law of sines) when d > 2 largest, else every bin.
void reachable_bins(const sim::Vec2& from, const sim::Vec2& at, double largest, int bins,
                    unsigned char* allowed);
// The turn history (LowerBoundOptions::route_cover_turn_history): the bins at `at` that a
// leg from `from` can arrive in when it leaves `from` in a bin `leaving` allows: among
// reachable_bins, those that limit_arrivals (lower_bound_turning.h; `first` and `count` of
// this leg) allows after one of those departure bins.
void arrival_bins(const sim::Vec2& from, const sim::Vec2& at, const unsigned char* leaving,
                  const std::int16_t* first, const std::int16_t* count, double largest, int bins,
                  unsigned char* allowed);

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
  // The same for agent a's route whose first point is j, reached with `left` metres of
  // its budget (m: `left` in buckets, rounded down): a table that knows the heading each
  // agent's first leg arrives with (the turning table with FirstTurns) prices the turn
  // there; by default the agent does not matter.
  [[nodiscard]] virtual double most_from(int /*a*/, int j, double /*left*/, int m) const {
    return most(m, j);
  }
  virtual void route_from(int /*a*/, int j, double /*left*/, int m, std::vector<int>& cover) const {
    route(m, j, cover);
  }
};

// The turns at each agent's first two points, for plans DubinsCostModel flies (the fleet's
// arrivals, on visit points alone, none left out): the first leg is the shortest path with
// free final heading from the agent's pose, so the heading it arrives with is known, and so
// are the second leg's whole flight from there and the third's after it. For agent a's
// first point j, its e-th nearest l = N_j[e] and l's f-th nearest l' (e, f < turning):
//   second[s2], s2 = (a * points + j) * turning + e: the leg j -> l as flown, less what the
//     table prices at its end for it (the bisector half of a leg of at most 2 R at the
//     heading it arrives with), so that with the table's terms after it (the route going
//     on beyond l's turning nearest, or ending at l) it is never priced above its flight;
//   second_flown[s2]: that leg as flown;
//   third[s2 * turning + f]: the leg l -> l' as flown after it, less what the table prices
//     at its end.
struct FirstTurns {
  int points = 0;
  int turning = 0;
  std::vector<double> second;
  std::vector<double> second_flown;
  std::vector<double> third;
};
[[nodiscard]] FirstTurns first_turns(const Graph& g, const CoverGraph& c, const Problem& problem,
                                     int turning, double radius, int headings,
                                     double arrival_radius);

// Straight legs (2-cycles eliminated).
[[nodiscard]] std::unique_ptr<PrizeTable> straight_table(const CoverGraph& c, int rows);
// Straight legs, and the turn at every point a route reaches from one of its `turning`
// nearest and leaves to one of its nearest (turn_excess_lower_bound with `radius` and
// `headings` bins: both legs' halves next to it); a route's first and last points and
// points reached otherwise turn for nothing.
// With `arrival_radius` > 0 (the fleet's largest turn radius R; for plans DubinsCostModel
// flies, on visit points alone, none left out) a leg longer than 2 R is priced whole where
// it leaves, over the headings the leg before it can arrive with (arrival_turn_excess in
// lower_bound_cover_turning.cpp); with `history` too, a leg out of a point reached by two
// turning legs in a row over the headings the second arrives with from those the first
// arrives with (LowerBoundOptions::route_cover_turn_history).
// With `first` (not null; it must outlive the table), each agent's route prices the turn
// at its first point by it (most_from, route_from).
[[nodiscard]] std::unique_ptr<PrizeTable> turning_table(const Graph& g, const CoverGraph& c,
                                                        int rows, int turning, double radius,
                                                        int headings, double arrival_radius,
                                                        bool history,
                                                        const FirstTurns* first = nullptr);

// The routes the cover's prizes were priced with (column generation's restricted master;
// lower_bound_cover_master.cpp, docs/CCS.md "The cover's LP"): each agent's best routes
// as the tables found them, with the time they were found within (a route found within T
// is within every longer time).
class CoverRoutes {
 public:
  CoverRoutes(int points, int agents) : points_(points), agents_(agents) {}
  // `visits`: how often the route passes each point (`points` entries).
  void add(int agent, double time, const std::vector<int>& visits);
  // Prizes (>= 0, summing to 1) under which the routes found within `time` collect least:
  // the sum over the agents of the most one of its routes collects, approximately
  // minimised by `steps` steps of entropic mirror descent from `start` (a heuristic: any
  // prizes give a bound once the tables price them). *value: that sum at the prizes
  // returned.
  [[nodiscard]] std::vector<double> least_prizes(double time, std::vector<double> start, int steps,
                                                 double* value) const;
  // The sum over the agents of the most one of its routes found within `time` collects.
  [[nodiscard]] double collects(double time, const std::vector<double>& u) const {
    return collected(time, u, nullptr);
  }

 private:
  struct Route {
    int agent;
    double time;
    std::size_t first, end;  // its visits in visits_
  };
  // The sum over the agents of their best route's prizes; with `counts`, those routes'
  // visits per point.
  double collected(double time, const std::vector<double>& u, std::vector<double>* counts) const;
  int points_, agents_;
  std::vector<Route> routes_;
  std::vector<std::pair<std::int32_t, std::int32_t>> visits_;  // (point, times)
};

}  // namespace csl::ccs::lower_bound_internal
