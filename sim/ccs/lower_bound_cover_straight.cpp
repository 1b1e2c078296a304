#include <algorithm>
#include <array>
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
    // Per mask, the best so far and its next step (the masks innermost: the states of one
    // point at one budget lie together, so one read of them serves every mask); the legs
    // whose memory after does not depend on the mask, once for all masks (`same`).
    std::array<float, kMostMasks> best{};
    std::array<std::int8_t, kMostMasks> next{};
    const int masks = masks_;
    for (int m = 0; m < rows_; ++m) {
      float row_best = -1;
      std::int32_t row_best_at = 0;
      for (int j = 0; j < p_; ++j) {
        std::fill_n(best.begin(), masks, 0.0F);  // ending at j collects nothing more
        std::fill_n(next.begin(), masks, kEnd);
        float same = 0;
        std::int8_t same_next = kEnd;
        for (int e = 0; e < k; ++e) {
          const int w = c_.near_w[c_.slot(j, e)];
          if (w > m) break;  // ascending
          const float* values = &best_[state(m - w, c_.near_to[c_.slot(j, e)], 0)];
          if (const int after = c_.same_after[c_.slot(j, e)]; after >= 0) {
            if (values[after] > same) same = values[after], same_next = static_cast<std::int8_t>(e);
            continue;
          }
          const std::int16_t* after = &c_.remembered[c_.slot(j, e) * masks];
          for (int mask = 0; mask < masks; ++mask) {
            if (after[mask] < 0) continue;  // in the memory
            const float v = values[after[mask]];
            if (v > best[mask]) best[mask] = v, next[mask] = static_cast<std::int8_t>(e);
          }
        }
        // Beyond the nearest: on from the best point, with the least memory.
        if (c_.far_w[j] <= m && row_best_[m - c_.far_w[j]] > same) {
          same = row_best_[m - c_.far_w[j]];
          same_next = kFar;
        }
        for (int mask = 0; mask < masks; ++mask) {
          if (same > best[mask]) best[mask] = same, next[mask] = same_next;
          best_[state(m, j, mask)] = float_at_least(u[j] + best[mask]);
          next_[state(m, j, mask)] = next[mask];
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
