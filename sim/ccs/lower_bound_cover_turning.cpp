#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/ccs/lower_bound_route_cover.h"
#include "sim/ccs/lower_bound_turning.h"
#include "sim/ccs/turn_excess.h"
#include "sim/geometry/dubins.h"
#include "sim/geometry/pose.h"

// The route cover's table with the turns priced (lower_bound_route_cover.cpp for why it
// is a relaxation). A route passes a point l between k and l' with one heading; the halves
// of its two legs next to l fly at least turn_excess_lower_bound(k, l, l') beyond their
// straight lines (turn_excess.h), disjoint from every other leg's halves and from the
// first leg. So the state is the leg a route has just flown: S(m, k, i), at l = k's i-th
// nearest, arrived from k with m buckets left; its next leg to l' among l's nearest costs
// |l l'| plus that term (rounded down together); a leg beyond them, or a route's first
// point (F(m, y): no leg before it), pays no turn, except an agent's first point with
// FirstTurns (most_from): its legs to one of that point's turning nearest l and on to one
// of l's are the legs as the agent flies them from the heading its first leg arrives with,
// the last less what S (or H) then prices at its end (the bisector half of a leg of at
// most 2 R, at the bin it arrives in: so the leg is counted once), into S (H) there; or
// the leg to l so, and on from l as G goes (its least turn at l, over the legs that
// arrive, is at most what l's part of the leg to l and the next one's fly). A route
// cannot go straight back (the state knows where it came from), nor to a point in its
// memory (CoverGraph::memory: each state also holds the route's memory at the point it
// is at).
// With the turn history (LowerBoundOptions::route_cover_turn_history, with the fleet's
// arrivals) a leg from S to one of l's turning nearest l' leads to H(m, k, i, e): at
// l' = N_l[e], arrived from l, which was reached from k. DubinsCostModel's vehicle passes
// l with the heading k -> l arrives with (within reachable_bins) and l' with the one
// l -> l' arrives with from it, so the turn at l' (l' -> l'' among its turning nearest) is
// priced over arrival_bins at l', fewer than after l -> l' from any heading; H then goes
// on to H(l, e, f). Every route S allowed is still there, priced no lower than S priced it
// and never above what it flies.
// Values are kept as floats rounded up (never below the most they stand for).

namespace csl::ccs::lower_bound_internal {

namespace {
using sim::kTwoPi;
}  // namespace

void reachable_bins(const sim::Vec2& from, const sim::Vec2& at, double largest, int bins,
                    unsigned char* allowed) {
  const double in = (at - from).norm();
  const double w = kTwoPi / bins;
  const double chord = std::atan2(at.y() - from.y(), at.x() - from.x());
  const double reach = in > 2 * largest ? std::asin(2 * largest / in) + w / 2 + kWiden : kTwoPi;
  for (int b = 0; b < bins; ++b) {
    allowed[b] = std::abs(std::remainder((b + 0.5) * w - chord, kTwoPi)) <= reach ? 1 : 0;
  }
}

void arrival_bins(const sim::Vec2& from, const sim::Vec2& at, const unsigned char* leaving,
                  const std::int16_t* first, const std::int16_t* count, double largest, int bins,
                  unsigned char* allowed) {
  reachable_bins(from, at, largest, bins, allowed);
  for (int a = 0; a < bins; ++a) {
    if (!allowed[a]) continue;
    const int end = (a + bins / 2) % bins;  // limit_arrivals' bins are the arrival end's
    bool possible = false;
    for (int k = 0; k < bins && !possible; ++k) {
      possible = leaving[k] && ((end - first[k]) % bins + bins) % bins < count[k];
    }
    allowed[a] = possible ? 1 : 0;
  }
}

namespace {

constexpr std::int32_t kNever = std::numeric_limits<std::int32_t>::max();

// With the fleet's arrivals (plans DubinsCostModel flies), the turn at l between legs
// k -> l and l -> l', each leg priced by one of two rules that depend on the leg alone, so
// that both of its ends apply the same one: a leg of more than 2 R (R: the fleet's largest
// turn radius) flies at least its whole fleet_leg_least over the heading it leaves with
// (and at least its bisector half there: the more of both), priced where it leaves; a
// shorter one its two bisector halves, one at each end (turn_excess.h). The heading at l
// is the one the leg k -> l arrives with and l -> l' leaves with; when k -> l is longer
// than 2 R it is a turn then a straight (DubinsCostModel flies the shortest path with free
// final heading), so it arrives within asin(2 R / d) of its chord (fleet_arrival.cpp, the
// law of sines; reachable_bins). The term: the least over the heading bins at l that
// `allowed` keeps (reachable_bins', or arrival_bins' with the turn history) of both legs'
// parts at l (the lower ends of each bin, as turn_excess_lower_bound). Through two short
// legs it is turn_excess_lower_bound's.
double arrival_turn_excess(const sim::Vec2& from, const sim::Vec2& at, const sim::Vec2& to,
                           double least, double largest, int bins, const unsigned char* allowed) {
  const bool long_in = (at - from).norm() > 2 * largest, long_out = (to - at).norm() > 2 * largest;
  std::vector<double> arrival(bins), departure(bins), whole(bins, 0.0);
  turn_excess_row(at, from, least, bins, arrival.data());  // turned by pi: arriving from `from`
  turn_excess_row(at, to, least, bins, departure.data());
  if (long_out) leg_excess(at, to, least, bins, whole.data());
  double term = std::numeric_limits<double>::infinity();
  for (int b = 0; b < bins; ++b) {
    if (!allowed[b]) continue;
    const double in_part = long_in ? 0.0 : arrival[(b + bins / 2) % bins];
    const double out_part = long_out ? std::max(whole[b], departure[b]) : departure[b];
    term = std::min(term, in_part + out_part);
  }
  return term == std::numeric_limits<double>::infinity() ? 0.0 : term;
}

class TurningTable final : public PrizeTable {
 public:
  TurningTable(const Graph& g, const CoverGraph& c, int rows, int turning, double radius,
               int headings, double arrival_radius, bool history, const FirstTurns* first_points)
      : c_(c), first_(first_points), rows_(rows), p_(c.size()), k_(c.neighbours),
        t_(std::min(turning, c.neighbours)),
        masks_(c.masks()), history_(history && arrival_radius > 0),
        leg_(static_cast<std::size_t>(p_) * t_ * t_),
        onward_w_(static_cast<std::size_t>(p_) * (k_ - t_), kNever),
        leg2_(history_ ? static_cast<std::size_t>(p_) * t_ * t_ * t_ : 0),
        s_(states()), s_next_(states()), s2_(history_ ? states() * t_ : 0),
        s2_next_(history_ ? states() * t_ : 0), g_(cells()), g_next_(cells()), f_(cells()),
        f_next_(cells()), f_best_(rows), f_best_at_(rows) {
    if (first_ != nullptr) {
      f_onward_.resize(static_cast<Index>(rows_) * p_);
      f_onward_next_.resize(f_onward_.size());
    }
    const int bins = std::max(2, headings + headings % 2);
    std::vector<unsigned char> at_l(bins), at_next(bins);
    auto point = [&](int q) -> const sim::Vec2& { return g.at[c_.node[q]]; };
    // The turn at l between k -> l and l -> next; at_l: reachable_bins of k -> l (with the
    // fleet's arrivals, set once per leg k -> l below).
    auto turn = [&](int k, int l, int next) {
      if (arrival_radius > 0) {
        return arrival_turn_excess(point(k), point(l), point(next), radius, arrival_radius, bins, at_l.data());
      }
      return turn_excess_lower_bound(point(k), point(l), point(next), radius, headings);
    };
    for (int k = 0; k < p_; ++k) {
      for (int i = 0; i < t_; ++i) {
        const int l = c_.near_to[c_.slot(k, i)];
        if (arrival_radius > 0) reachable_bins(point(k), point(l), arrival_radius, bins, at_l.data());
        for (int e = 0; e < k_; ++e) {
          const int next = c_.near_to[c_.slot(l, e)];
          if (e < t_) {
            leg_[turning_slot(k, i) * t_ + e] =
                next == k ? kNever : c_.buckets(c_.near_metres[c_.slot(l, e)] + turn(k, l, next));
          } else {
            // Shared by every leg that arrives at l: the least turn over them.
            std::int32_t& w = onward_w_[static_cast<std::size_t>(l) * (k_ - t_) + (e - t_)];
            w = std::min(w, c_.buckets(c_.near_metres[c_.slot(l, e)] + (next == k ? 0 : turn(k, l, next))));
          }
        }
      }
    }
    if (!history_) return;
    // The turn history: at l' = N_l[e], arrived from l = N_k[i], which was reached from k;
    // the heading at l' is one l -> l' arrives with from a heading k -> l arrives with.
    // limit_arrivals of each leg to a turning nearest, once.
    std::vector<std::int16_t> first(static_cast<std::size_t>(p_) * t_ * bins), count(first.size());
    for (int l = 0; l < p_; ++l) {
      for (int e = 0; e < t_; ++e) {
        const std::size_t at = turning_slot(l, e) * bins;
        limit_arrivals(point(l), point(c_.near_to[c_.slot(l, e)]), radius, arrival_radius, bins,
                       &first[at], &count[at]);
      }
    }
    for (int k = 0; k < p_; ++k) {
      for (int i = 0; i < t_; ++i) {
        const int l = c_.near_to[c_.slot(k, i)];
        reachable_bins(point(k), point(l), arrival_radius, bins, at_l.data());
        for (int e = 0; e < t_; ++e) {
          const int at = c_.near_to[c_.slot(l, e)];
          std::int32_t* legs = &leg2_[history_slot(k, i, e) * t_];
          if (at == k) {  // straight back: never taken
            std::fill_n(legs, t_, kNever);
            continue;
          }
          const std::size_t limits = turning_slot(l, e) * bins;
          arrival_bins(point(l), point(at), at_l.data(), &first[limits], &count[limits], arrival_radius,
                       bins, at_next.data());
          for (int f = 0; f < t_; ++f) {
            const int next = c_.near_to[c_.slot(at, f)];
            legs[f] = next == l ? kNever
                                : c_.buckets(c_.near_metres[c_.slot(at, f)] +
                                             arrival_turn_excess(point(l), point(at), point(next), radius,
                                                                 arrival_radius, bins, at_next.data()));
          }
        }
      }
    }
  }

  [[nodiscard]] int rows() const override { return rows_; }
  // A route starts with nothing in its memory but its first point.
  [[nodiscard]] double most(int m, int j) const override { return f_[cell(m, j, 0)]; }

  void fill(const std::vector<double>& u) override {
    if (first_ != nullptr) u_ = u;
    const int onward = k_ - t_;
    BestPerMask step(c_);
    for (int m = 0; m < rows_; ++m) {
      // G(m, l, mask): on from l, arrived from some point, to one of l's nearest beyond its
      // turning nearest (the least turn at l over the legs that arrive), or beyond them all.
      for (int l = 0; l < p_; ++l) {
        step.start(kEnd);
        const std::int32_t* legs = &onward_w_[static_cast<std::size_t>(l) * onward];
        for (int e = 0; e < onward; ++e) {
          if (legs[e] <= m) step.offer(&f_[cell(m - legs[e], c_.near_to[c_.slot(l, t_ + e)], 0)], l, t_ + e);
        }
        offer_far(step, l, m);
        for (int mask = 0; mask < masks_; ++mask) {
          g_[cell(m, l, mask)] = step.best(mask);  // a table value
          g_next_[cell(m, l, mask)] = step.next(mask);
        }
      }
      // H(m, k, i, e, mask) (the turn history): at l' = N_l[e], arrived from l = N_k[i],
      // reached from k; ending there, on to one of l's turning nearest (the turn at l' for
      // these two legs), or G.
      for (int k = 0; k < p_ && history_; ++k) {
        for (int i = 0; i < t_; ++i) {
          const int l = c_.near_to[c_.slot(k, i)];
          for (int e = 0; e < t_; ++e) {
            const int at = c_.near_to[c_.slot(l, e)];
            step.start(kOnward);
            for (int mask = 0; mask < masks_; ++mask) step.set(mask, g_[cell(m, at, mask)]);
            const std::int32_t* legs = &leg2_[history_slot(k, i, e) * t_];
            for (int f = 0; f < t_; ++f) {
              if (legs[f] <= m) step.offer(&s2_[history_state(m - legs[f], l, e, f, 0)], at, f);
            }
            step.finish();
            for (int mask = 0; mask < masks_; ++mask) {
              s2_[history_state(m, k, i, e, mask)] = float_at_least(u[at] + step.best(mask));
              s2_next_[history_state(m, k, i, e, mask)] = step.next(mask);
            }
          }
        }
      }
      // S(m, k, i, mask): arrived at l from k; ending there, on to one of l's turning
      // nearest (the turn at l for this leg; then H with the turn history), or G.
      for (int k = 0; k < p_; ++k) {
        for (int i = 0; i < t_; ++i) {
          const int l = c_.near_to[c_.slot(k, i)];
          step.start(kOnward);
          for (int mask = 0; mask < masks_; ++mask) step.set(mask, g_[cell(m, l, mask)]);
          const std::int32_t* legs = &leg_[turning_slot(k, i) * t_];
          for (int e = 0; e < t_; ++e) {
            if (legs[e] > m) continue;
            step.offer(history_ ? &s2_[history_state(m - legs[e], k, i, e, 0)] : &s_[state(m - legs[e], l, e, 0)],
                       l, e);
          }
          step.finish();
          for (int mask = 0; mask < masks_; ++mask) {
            s_[state(m, k, i, mask)] = float_at_least(u[l] + step.best(mask));
            s_next_[state(m, k, i, mask)] = step.next(mask);
          }
        }
      }
      // F(m, y, mask): a route's first point y, or one reached by a leg whose end turns
      // for nothing.
      double row_best = -1;
      int row_best_at = 0;
      for (int y = 0; y < p_; ++y) {
        step.start(kEnd);
        for (int i = 0; i < k_; ++i) {
          const int w = c_.near_w[c_.slot(y, i)];
          if (w > m) break;  // ascending
          step.offer(i < t_ ? &s_[state(m - w, y, i, 0)] : &f_[cell(m - w, c_.near_to[c_.slot(y, i)], 0)], y, i);
        }
        offer_far(step, y, m);
        for (int mask = 0; mask < masks_; ++mask) {
          f_[cell(m, y, mask)] = float_at_least(u[y] + step.best(mask));
          f_next_[cell(m, y, mask)] = step.next(mask);
        }
        if (f_[cell(m, y, 0)] > row_best) row_best = f_[cell(m, y, 0)], row_best_at = y;
      }
      f_best_[m] = static_cast<float>(row_best);
      f_best_at_[m] = row_best_at;
      if (first_ != nullptr) fill_onward(m);
    }
  }

  [[nodiscard]] double most_from(int a, int j, double left, int m) const override {
    if (first_ == nullptr) return most(m, j);
    return best_start(a, j, left, m).value;
  }

  void route_from(int a, int j, double left, int m, std::vector<int>& cover) const override {
    if (first_ == nullptr) return route(m, j, cover);
    const Start best = best_start(a, j, left, m);
    ++cover[j];
    if (best.e >= 0) {
      const int l = c_.near_to[c_.slot(j, best.e)];
      const int at_l = c_.after(j, best.e, 0);
      ++cover[l];
      if (best.f < 0) {
        trace_onward(best.row, l, at_l, cover);
      } else if (history_) {
        trace(best.row, l, j, best.e, best.f, c_.after(l, best.f, at_l), cover);
      } else {
        trace(best.row, l, l, best.f, -1, c_.after(l, best.f, at_l), cover);
      }
      return;
    }
    const std::int8_t next = f_onward_next_[onward_cell(m, j)];
    if (next == kEnd) return;
    if (next == kFar) {
      m -= c_.far_w[j];
      trace(m, f_best_at_[m], -1, -1, -1, 0, cover);
      return;
    }
    trace(m - c_.near_w[c_.slot(j, next)], c_.near_to[c_.slot(j, next)], -1, -1, -1,
          c_.after(j, next, 0), cover);
  }

  void route(int m, int j, std::vector<int>& cover) const override {
    trace(m, j, -1, -1, -1, 0, cover);
  }

 private:
  static constexpr std::int8_t kOnward = -3;  // S's and H's next: as G says

  // The points of the best route on from a state: F(m, j, mask) while from < 0;
  // S(m, from, i, mask) (at l = from's i-th nearest) while e < 0; else
  // H(m, from, i, e, mask) (at l's e-th nearest).
  void trace(int m, int j, int from, int i, int e, int mask, std::vector<int>& cover) const {
    for (int guard = 0; guard <= 2 * rows_; ++guard) {
      const int l = from < 0 ? -1 : c_.near_to[c_.slot(from, i)];
      const int at = from < 0 ? j : e < 0 ? l : c_.near_to[c_.slot(l, e)];
      ++cover[at];
      std::int8_t next = from < 0 ? f_next_[cell(m, j, mask)]
                         : e < 0  ? s_next_[state(m, from, i, mask)]
                                  : s2_next_[history_state(m, from, i, e, mask)];
      std::int32_t w = 0;
      if (next == kOnward) {
        next = g_next_[cell(m, at, mask)];
        if (next >= 0) w = onward_w_[static_cast<std::size_t>(at) * (k_ - t_) + (next - t_)];
      } else if (next >= 0) {
        w = from < 0 ? c_.near_w[c_.slot(at, next)]
            : e < 0  ? leg_[turning_slot(from, i) * t_ + next]
                     : leg2_[history_slot(from, i, e) * t_ + next];
      }
      if (next == kEnd) return;
      if (next == kFar) {
        m -= c_.far_w[at];
        j = f_best_at_[m];
        from = -1, e = -1;
        mask = 0;
        continue;
      }
      m -= w;
      mask = c_.after(at, next, mask);
      if (next >= t_) {  // beyond the turning nearest: F there
        j = c_.near_to[c_.slot(at, next)];
        from = -1, e = -1;
      } else if (from < 0 || (e < 0 && !history_)) {  // into S(at, next)
        from = at, i = next, e = -1;
      } else if (e < 0) {  // S into H(from, i, next)
        e = next;
      } else {  // H into H(l, e, next)
        from = l, i = e, e = next;
      }
    }
  }

  // F(m, y) of a route's first point without its legs to y's turning nearest (mask 0: a
  // first point's memory), for most_from: ending at y, a leg beyond the turning nearest
  // (turning for nothing at y, as F), or beyond them all.
  void fill_onward(int m) {
    for (int y = 0; y < p_; ++y) {
      float best = 0;
      std::int8_t next = kEnd;
      for (int i = t_; i < k_; ++i) {
        const int w = c_.near_w[c_.slot(y, i)];
        if (w > m) break;  // ascending
        const float v = f_[cell(m - w, c_.near_to[c_.slot(y, i)], c_.after(y, i, 0))];
        if (v > best) best = v, next = static_cast<std::int8_t>(i);
      }
      if (c_.far_w[y] <= m && f_best_[m - c_.far_w[y]] > best) {
        best = f_best_[m - c_.far_w[y]], next = kFar;
      }
      f_onward_[onward_cell(m, y)] = float_at_least(u_[y] + best);
      f_onward_next_[onward_cell(m, y)] = next;
    }
  }

  // Where agent a's best route from its first point j goes (best_start): on from j as F
  // goes beyond j's turning nearest (e < 0); to l = N_j[e] and on from l as G goes, or
  // ending there (f < 0); or on to N_l[f], into the state there.
  struct Start {
    double value = 0;
    int e = -1, f = -1;
    int row = 0;  // the budget at the point the state is read at
  };

  // The most agent a's route collects from its first point j, the turns at j and at the
  // next point l = N_j[e] (one of j's turning nearest) flown as its first leg arrives
  // (FirstTurns), then S (or H) at l's turning nearest; or from l as G goes (its least turn
  // at l over the legs that arrive, j -> l among them); or F's ways on from j beyond its
  // turning nearest.
  [[nodiscard]] Start best_start(int a, int j, double left, int m) const {
    Start best{f_onward_[onward_cell(m, j)], -1, -1, m};
    const Index seconds = (static_cast<Index>(a) * first_->points + j) * first_->turning;
    for (int e = 0; e < t_; ++e) {
      const int l = c_.near_to[c_.slot(j, e)];
      const int at_l = c_.after(j, e, 0);
      const double rest = left - first_->second[seconds + e];
      if (!(rest >= 0)) continue;
      const int row = bucket_row(rest);
      const double onward = u_[j] + u_[l] + g_[cell(row, l, at_l)];
      if (onward > best.value) best = {onward, e, -1, row};
      const double rest2 = left - first_->second_flown[seconds + e];
      for (int f = 0; f < t_; ++f) {
        const int next = c_.near_to[c_.slot(l, f)];
        const int at_next = c_.after(l, f, at_l);
        if (next == j || at_next < 0) continue;  // straight back, or in the memory
        const double rest3 = rest2 - first_->third[(seconds + e) * first_->turning + f];
        if (!(rest3 >= 0)) continue;
        const int row3 = bucket_row(rest3);
        const double v = u_[j] + u_[l] +
                         (history_ ? s2_[history_state(row3, j, e, f, at_next)]
                                   : s_[state(row3, l, f, at_next)]);
        if (v > best.value) best = {v, e, f, row3};
      }
    }
    return best;
  }

  [[nodiscard]] int bucket_row(double metres) const {
    return std::min(rows_ - 1, static_cast<int>(std::floor(metres / c_.bucket)));
  }

  // The points of the best route on from l as G goes (the route's memory `mask` there).
  void trace_onward(int m, int l, int mask, std::vector<int>& cover) const {
    const std::int8_t next = g_next_[cell(m, l, mask)];
    if (next == kEnd) return;
    if (next == kFar) {
      m -= c_.far_w[l];
      trace(m, f_best_at_[m], -1, -1, -1, 0, cover);
      return;
    }
    trace(m - onward_w_[static_cast<Index>(l) * (k_ - t_) + (next - t_)],
          c_.near_to[c_.slot(l, next)], -1, -1, -1, c_.after(l, next, mask), cover);
  }

  // Beyond the nearest: on from the best first point (empty memory); then the step is done.
  void offer_far(BestPerMask& step, int at, int m) const {
    if (c_.far_w[at] <= m) step.offer_every_mask(f_best_[m - c_.far_w[at]], kFar);
    step.finish();
  }

  using Index = std::size_t;
  [[nodiscard]] Index turning_slot(int j, int i) const { return static_cast<Index>(j) * t_ + i; }
  [[nodiscard]] Index history_slot(int k, int i, int e) const { return turning_slot(k, i) * t_ + e; }
  [[nodiscard]] Index cells() const { return static_cast<Index>(rows_) * p_ * masks_; }
  [[nodiscard]] Index onward_cell(int m, int j) const { return static_cast<Index>(m) * p_ + j; }
  [[nodiscard]] Index states() const { return cells() * t_; }
  [[nodiscard]] Index cell(int m, int j, int mask) const {
    return (static_cast<Index>(m) * p_ + j) * masks_ + mask;
  }
  [[nodiscard]] Index state(int m, int k, int i, int mask) const {
    return ((static_cast<Index>(m) * p_ + k) * t_ + i) * masks_ + mask;
  }
  [[nodiscard]] Index history_state(int m, int k, int i, int e, int mask) const {
    return (((static_cast<Index>(m) * p_ + k) * t_ + i) * t_ + e) * masks_ + mask;
  }

  const CoverGraph& c_;
  const FirstTurns* first_;  // null: a route's first point turns for nothing
  int rows_, p_, k_, t_;  // t_: the turning nearest (the first t_ of the k_ nearest)
  int masks_;             // of the routes' memory (CoverGraph::memory)
  bool history_;          // H's states (LowerBoundOptions::route_cover_turn_history)
  // [turning_slot(k, i) * t_ + e], e < t_: buckets on from l = N_k[i] to N_l[e], the turn
  // at l included.
  std::vector<std::int32_t> leg_;
  // [l * (k_ - t_) + e - t_], e >= t_: buckets on from l to N_l[e], the least turn at l
  // over the legs that arrive from the points l is a turning nearest of.
  std::vector<std::int32_t> onward_w_;
  // [history_slot(k, i, e) * t_ + f]: buckets on from l' = N_l[e] (l = N_k[i]) to N_l'[f],
  // the turn at l' by the headings l -> l' arrives with from those k -> l arrives with.
  std::vector<std::int32_t> leg2_;
  std::vector<float> s_;  // [state(m, k, i, mask)], i < t_
  std::vector<std::int8_t> s_next_;  // e < t_, kOnward or kEnd
  std::vector<float> s2_;  // [history_state(m, k, i, e, mask)]: H
  std::vector<std::int8_t> s2_next_;
  std::vector<float> g_;  // [cell(m, l, mask)]
  std::vector<std::int8_t> g_next_;
  std::vector<float> f_;  // [cell(m, y, mask)]
  std::vector<std::int8_t> f_next_;
  std::vector<float> f_best_;  // [m]: the most over the first points (empty memory), and where
  std::vector<int> f_best_at_;
  // With first_: the prizes, and F without the legs to the turning nearest (mask 0).
  std::vector<double> u_;
  std::vector<float> f_onward_;  // [onward_cell(m, y)]
  std::vector<std::int8_t> f_onward_next_;
};

}  // namespace

std::unique_ptr<PrizeTable> turning_table(const Graph& g, const CoverGraph& c, int rows,
                                          int turning, double radius, int headings,
                                          double arrival_radius, bool history,
                                          const FirstTurns* first) {
  return std::make_unique<TurningTable>(g, c, rows, turning, radius, headings, arrival_radius,
                                        history, first);
}

FirstTurns first_turns(const Graph& g, const CoverGraph& c, const Problem& problem, int turning,
                       double radius, int headings, double arrival_radius) {
  FirstTurns f;
  f.points = c.size();
  f.turning = std::min(turning, c.neighbours);
  const int agents = static_cast<int>(problem.agents.size());
  const std::size_t seconds = static_cast<std::size_t>(agents) * f.points * f.turning;
  f.second.resize(seconds);
  f.second_flown.resize(seconds);
  f.third.resize(seconds * f.turning);
  const int bins = std::max(2, headings + headings % 2);
  const double w = kTwoPi / bins;
  std::vector<double> row(bins);
  auto point = [&](int q) -> const sim::Vec2& { return g.at[c.node[q]]; };
  // The leg from `from` (the point `at` is at) to `to` as flown from `at`: its metres,
  // those less what the table prices at its end for it, and the pose it arrives with.
  struct Leg {
    double flown, counted;
    sim::Pose end;
  };
  auto fly = [&](const Agent& agent, const sim::Pose& at, int from, int to, double straight) {
    if (agent.turn_radius <= 0) return Leg{straight, straight, sim::Pose{point(to), 0}};
    const sim::PointPath path = sim::dubins_to_point(at, point(to), agent.turn_radius);
    double priced_at_end = 0;
    if (straight <= 2 * arrival_radius) {
      turn_excess_row(point(to), point(from), radius, bins, row.data());
      const double heading = std::remainder(path.end.heading, kTwoPi);
      const int b = std::min(bins - 1, static_cast<int>((heading < 0 ? heading + kTwoPi : heading) / w));
      priced_at_end = row[(b + bins / 2) % bins];
    }
    // Never below the straight leg (up to rounding), which the table would count.
    return Leg{path.length * (1 - 1e-9), std::max(straight, path.length - priced_at_end) * (1 - 1e-9),
               path.end};
  };
  for (int a = 0; a < agents; ++a) {
    const Agent& agent = problem.agents[a];
    const sim::PreparedPose start(agent.pose);
    for (int j = 0; j < f.points; ++j) {
      // The pose the first leg arrives with (Graph::first_leg is this path's length).
      const sim::Pose at_j = agent.turn_radius > 0
                                 ? sim::dubins_to_point(start, point(j), agent.turn_radius).end
                                 : sim::Pose{point(j), 0};
      for (int e = 0; e < f.turning; ++e) {
        const std::size_t s2 = (static_cast<std::size_t>(a) * f.points + j) * f.turning + e;
        const int l = c.near_to[c.slot(j, e)];
        const Leg second = fly(agent, at_j, j, l, c.near_metres[c.slot(j, e)]);
        f.second[s2] = second.counted;
        f.second_flown[s2] = second.flown;
        for (int k = 0; k < f.turning; ++k) {
          const int next = c.near_to[c.slot(l, k)];
          f.third[s2 * f.turning + k] =
              fly(agent, second.end, l, next, c.near_metres[c.slot(l, k)]).counted;
        }
      }
    }
  }
  return f;
}

}  // namespace csl::ccs::lower_bound_internal
