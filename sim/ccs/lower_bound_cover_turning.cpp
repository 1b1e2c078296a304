#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/ccs/lower_bound_route_cover.h"
#include "sim/ccs/turn_excess.h"

// The route cover's table with the turns priced (lower_bound_route_cover.cpp for why it
// is a relaxation). A route passes a point l between k and l' with one heading; the halves
// of its two legs next to l fly at least turn_excess_lower_bound(k, l, l') beyond their
// straight lines (turn_excess.h), disjoint from every other leg's halves and from the
// first leg. So the state is the leg a route has just flown: S(m, k, i), at l = k's i-th
// nearest, arrived from k with m buckets left; its next leg to l' among l's nearest costs
// |l l'| plus that term (rounded down together); a leg beyond them, or a route's first
// point (F(m, y): no leg before it), pays no turn. A route cannot go straight back (the
// state knows where it came from).
// Values are kept as floats rounded up (never below the most they stand for).

namespace csl::ccs::lower_bound_internal {

namespace {

constexpr std::int32_t kNever = std::numeric_limits<std::int32_t>::max();

// A float at least v.
float up(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

class TurningTable final : public PrizeTable {
 public:
  TurningTable(const Graph& g, const CoverGraph& c, int rows, int turning, double radius,
               int headings)
      : c_(c), rows_(rows), p_(c.size()), k_(c.neighbours), t_(std::min(turning, c.neighbours)),
        leg_(static_cast<std::size_t>(p_) * t_ * t_),
        onward_w_(static_cast<std::size_t>(p_) * (k_ - t_), kNever),
        s_(states()), s_next_(states()), g_(cells()), g_next_(cells()), f_(cells()),
        f_next_(cells()), f_best_(rows), f_best_at_(rows) {
    auto turn = [&](int k, int l, int next) {
      return turn_excess_lower_bound(g.at[c_.node[k]], g.at[c_.node[l]], g.at[c_.node[next]],
                                     radius, headings);
    };
    for (int k = 0; k < p_; ++k) {
      for (int i = 0; i < t_; ++i) {
        const int l = c_.near_to[slot(k, i)];
        for (int e = 0; e < k_; ++e) {
          const int next = c_.near_to[slot(l, e)];
          if (e < t_) {
            leg_[turning_slot(k, i) * t_ + e] =
                next == k ? kNever : c_.buckets(c_.near_metres[slot(l, e)] + turn(k, l, next));
          } else {
            // Shared by every leg that arrives at l: the least turn over them.
            std::int32_t& w = onward_w_[static_cast<std::size_t>(l) * (k_ - t_) + (e - t_)];
            w = std::min(w, c_.buckets(c_.near_metres[slot(l, e)] + (next == k ? 0 : turn(k, l, next))));
          }
        }
      }
    }
  }

  [[nodiscard]] int rows() const override { return rows_; }
  [[nodiscard]] double most(int m, int j) const override { return f_[cell(m, j)]; }

  void fill(const std::vector<double>& u) override {
    const int onward = k_ - t_;
    for (int m = 0; m < rows_; ++m) {
      // G(m, l): on from l, arrived from some point, to one of l's nearest beyond its
      // turning nearest (the least turn at l over the legs that arrive), or beyond them all.
      for (int l = 0; l < p_; ++l) {
        double best = 0;
        std::int8_t next = kEnd;
        const std::int32_t* legs = &onward_w_[static_cast<std::size_t>(l) * onward];
        for (int e = 0; e < onward; ++e) {
          if (legs[e] > m) continue;
          const double v = f_[cell(m - legs[e], c_.near_to[slot(l, t_ + e)])];
          if (v > best) best = v, next = static_cast<std::int8_t>(t_ + e);
        }
        if (c_.far_w[l] <= m && f_best_[m - c_.far_w[l]] > best) {
          best = f_best_[m - c_.far_w[l]];
          next = kFar;
        }
        g_[cell(m, l)] = static_cast<float>(best);  // a table value: a float already
        g_next_[cell(m, l)] = next;
      }
      // S(m, k, i): arrived at l from k; ending there, on to one of l's turning nearest
      // (the turn at l for this leg), or G.
      for (int k = 0; k < p_; ++k) {
        for (int i = 0; i < t_; ++i) {
          const int l = c_.near_to[slot(k, i)];
          double best = g_[cell(m, l)];
          std::int8_t next = kOnward;
          const std::int32_t* legs = &leg_[turning_slot(k, i) * t_];
          for (int e = 0; e < t_; ++e) {
            if (legs[e] > m) continue;
            const double v = s_[state(m - legs[e], l, e)];
            if (v > best) best = v, next = static_cast<std::int8_t>(e);
          }
          s_[state(m, k, i)] = up(u[l] + best);
          s_next_[state(m, k, i)] = next;
        }
      }
      // F(m, y): a route's first point y, or one reached by a leg whose end turns for
      // nothing.
      double row_best = -1;
      int row_best_at = 0;
      for (int y = 0; y < p_; ++y) {
        double best = 0;
        std::int8_t next = kEnd;
        for (int i = 0; i < k_; ++i) {
          const int w = c_.near_w[slot(y, i)];
          if (w > m) break;  // ascending
          const double v = i < t_ ? s_[state(m - w, y, i)] : f_[cell(m - w, c_.near_to[slot(y, i)])];
          if (v > best) best = v, next = static_cast<std::int8_t>(i);
        }
        if (c_.far_w[y] <= m && f_best_[m - c_.far_w[y]] > best) {
          best = f_best_[m - c_.far_w[y]];
          next = kFar;
        }
        const float value = up(u[y] + best);
        f_[cell(m, y)] = value;
        f_next_[cell(m, y)] = next;
        if (value > row_best) row_best = value, row_best_at = y;
      }
      f_best_[m] = static_cast<float>(row_best);
      f_best_at_[m] = row_best_at;
    }
  }

  void route(int m, int j, std::vector<int>& cover) const override {
    // The state S(m, from, i) (at l = from's i-th nearest), or F(m, j) while from < 0.
    int from = -1, i = -1;
    for (int guard = 0; guard <= 2 * rows_; ++guard) {
      const int at = from < 0 ? j : c_.near_to[slot(from, i)];
      ++cover[at];
      std::int8_t next = from < 0 ? f_next_[cell(m, j)] : s_next_[state(m, from, i)];
      std::int32_t w = 0;
      if (next == kOnward) {
        next = g_next_[cell(m, at)];
        if (next >= 0) w = onward_w_[static_cast<std::size_t>(at) * (k_ - t_) + (next - t_)];
      } else if (next >= 0) {
        w = from < 0 ? c_.near_w[slot(at, next)] : leg_[turning_slot(from, i) * t_ + next];
      }
      if (next == kEnd) return;
      if (next == kFar) {
        m -= c_.far_w[at];
        j = f_best_at_[m];
        from = -1;
        continue;
      }
      m -= w;
      if (next < t_) {
        from = at, i = next;
      } else {
        j = c_.near_to[slot(at, next)];
        from = -1;
      }
    }
  }

 private:
  static constexpr std::int8_t kOnward = -3;  // S's next: as G says

  using Index = std::size_t;
  [[nodiscard]] Index slot(int j, int i) const { return static_cast<Index>(j) * k_ + i; }
  [[nodiscard]] Index turning_slot(int j, int i) const { return static_cast<Index>(j) * t_ + i; }
  [[nodiscard]] Index cells() const { return static_cast<Index>(rows_) * p_; }
  [[nodiscard]] Index states() const { return cells() * t_; }
  [[nodiscard]] Index cell(int m, int j) const { return static_cast<Index>(m) * p_ + j; }
  [[nodiscard]] Index state(int m, int k, int i) const { return cell(m, k) * t_ + i; }

  const CoverGraph& c_;
  int rows_, p_, k_, t_;  // t_: the turning nearest (the first t_ of the k_ nearest)
  // [turning_slot(k, i) * t_ + e], e < t_: buckets on from l = N_k[i] to N_l[e], the turn
  // at l included.
  std::vector<std::int32_t> leg_;
  // [l * (k_ - t_) + e - t_], e >= t_: buckets on from l to N_l[e], the least turn at l
  // over the legs that arrive from the points l is a turning nearest of.
  std::vector<std::int32_t> onward_w_;
  std::vector<float> s_;  // [state(m, k, i)], i < t_
  std::vector<std::int8_t> s_next_;  // e < t_, kOnward or kEnd
  std::vector<float> g_;  // [cell(m, l)]
  std::vector<std::int8_t> g_next_;
  std::vector<float> f_;  // [cell(m, y)]
  std::vector<std::int8_t> f_next_;
  std::vector<float> f_best_;  // [m]: the most over the first points, and where
  std::vector<int> f_best_at_;
};

}  // namespace

std::unique_ptr<PrizeTable> turning_table(const Graph& g, const CoverGraph& c, int rows,
                                          int turning, double radius, int headings) {
  return std::make_unique<TurningTable>(g, c, rows, turning, radius, headings);
}

}  // namespace csl::ccs::lower_bound_internal
