#include <vector>

#include "sim/ccs/lower_bound_route_cover.h"

// The route cover's table with straight legs (lower_bound_route_cover.cpp for why it is a
// relaxation): the state is a point and the route's memory there (CoverGraph::memory), so
// a route passes no point again within a few legs. Values are kept as floats rounded up
// (never below the most they stand for).

namespace csl::ccs::lower_bound_internal {

namespace {

class StraightTable final : public PrizeTable {
 public:
  StraightTable(const CoverGraph& c, int rows)
      : c_(c), rows_(rows), p_(c.size()), masks_(c.masks()), best_(states()), next_(states()),
        row_best_(rows), row_best_at_(rows) {}

  [[nodiscard]] int rows() const override { return rows_; }
  // A route starts with nothing in its memory but its first point.
  [[nodiscard]] double most(int m, int j) const override { return best_[state(m, j, 0)]; }

  void fill(const std::vector<double>& u) override {
    const int k = c_.neighbours;
    BestPerMask step(c_);
    for (int m = 0; m < rows_; ++m) {
      float row_best = -1;
      std::int32_t row_best_at = 0;
      for (int j = 0; j < p_; ++j) {
        step.start(kEnd);
        for (int e = 0; e < k; ++e) {
          const int w = c_.near_w[c_.slot(j, e)];
          if (w > m) break;  // ascending
          step.offer(&best_[state(m - w, c_.near_to[c_.slot(j, e)], 0)], j, e);
        }
        // Beyond the nearest: on from the best point, with the least memory.
        if (c_.far_w[j] <= m) step.offer_every_mask(row_best_[m - c_.far_w[j]], kFar);
        step.finish();
        for (int mask = 0; mask < masks_; ++mask) {
          best_[state(m, j, mask)] = float_at_least(u[j] + step.best(mask));
          next_[state(m, j, mask)] = step.next(mask);
        }
        if (best_[state(m, j, 0)] > row_best) row_best = best_[state(m, j, 0)], row_best_at = j;
      }
      row_best_[m] = row_best;
      row_best_at_[m] = row_best_at;
    }
  }

  void route(int m, int j, std::vector<int>& cover) const override {
    int mask = 0;
    for (int guard = 0; j >= 0 && guard <= rows_; ++guard) {
      ++cover[j];
      const std::int8_t next = next_[state(m, j, mask)];
      if (next == kEnd) return;
      if (next == kFar) {
        m -= c_.far_w[j];
        j = row_best_at_[m];
        mask = 0;
        continue;
      }
      m -= c_.near_w[c_.slot(j, next)];
      mask = c_.after(j, next, mask);
      j = c_.near_to[c_.slot(j, next)];
    }
  }

 private:
  [[nodiscard]] std::size_t states() const { return static_cast<std::size_t>(rows_) * p_ * masks_; }
  [[nodiscard]] std::size_t state(int m, int j, int mask) const {
    return (static_cast<std::size_t>(m) * p_ + j) * masks_ + mask;
  }

  const CoverGraph& c_;
  int rows_, p_, masks_;
  std::vector<float> best_;         // [state(m, j, mask)]
  std::vector<std::int8_t> next_;   // its next point (a slot among j's nearest), kFar or kEnd
  std::vector<float> row_best_;     // [m]: the most over the points (empty memory), and where
  std::vector<std::int32_t> row_best_at_;
};

}  // namespace

std::unique_ptr<PrizeTable> straight_table(const CoverGraph& c, int rows) {
  return std::make_unique<StraightTable>(c, rows);
}

}  // namespace csl::ccs::lower_bound_internal
