#include <vector>

#include "sim/ccs/lower_bound_route_cover.h"

// The route cover's table with straight legs (lower_bound_route_cover.cpp for why it is a
// relaxation): a route may pass a point again, except straight back to the point it came
// from, so each cell keeps its best and the best whose next point differs.

namespace csl::ccs::lower_bound_internal {

namespace {

class StraightTable final : public PrizeTable {
 public:
  StraightTable(const CoverGraph& c, int rows)
      : c_(c), rows_(rows), p_(c.size()), best_(cells()), second_(cells()),
        best_next_(cells()), second_next_(cells()), row_best_(rows), row_best_at_(rows) {}

  [[nodiscard]] int rows() const override { return rows_; }
  [[nodiscard]] double most(int m, int j) const override { return best_[at(m, j)]; }

  void fill(const std::vector<double>& u) override {
    const int k = c_.neighbours;
    for (int m = 0; m < rows_; ++m) {
      double row_best = -1;
      std::int32_t row_best_at = 0;
      for (int j = 0; j < p_; ++j) {
        double v1 = 0, v2 = 0;  // ending at j collects nothing more
        std::int32_t n1 = kEnd, n2 = kEnd;
        auto offer = [&](double v, std::int32_t next) {
          if (v > v1) {
            v2 = v1, n2 = n1, v1 = v, n1 = next;
          } else if (v > v2) {
            v2 = v, n2 = next;
          }
        };
        const std::size_t base = static_cast<std::size_t>(j) * k;
        for (int i = 0; i < k; ++i) {
          const int w = c_.near_w[base + i];
          if (w > m) break;  // ascending
          const std::int32_t to = c_.near_to[base + i];
          offer(excluding(m - w, to, j), to);
        }
        if (c_.far_w[j] <= m) offer(row_best_[m - c_.far_w[j]], kFar);
        const std::size_t cell = at(m, j);
        best_[cell] = u[j] + v1;
        best_next_[cell] = n1;
        second_[cell] = u[j] + v2;
        second_next_[cell] = n2;
        if (best_[cell] > row_best) row_best = best_[cell], row_best_at = j;
      }
      row_best_[m] = row_best;
      row_best_at_[m] = row_best_at;
    }
  }

  void route(int m, int j, std::vector<int>& cover) const override {
    std::int32_t from = kEnd;  // none: the best, wherever it goes
    for (int guard = 0; j >= 0 && guard <= rows_; ++guard) {
      ++cover[j];
      const std::size_t cell = at(m, j);
      const std::int32_t next =
          from >= 0 && best_next_[cell] == from ? second_next_[cell] : best_next_[cell];
      if (next == kEnd) return;
      if (next == kFar) {
        m -= c_.far_w[j];
        from = kEnd;
        j = row_best_at_[m];
        continue;
      }
      const std::size_t base = static_cast<std::size_t>(j) * c_.neighbours;
      for (int i = 0; i < c_.neighbours; ++i) {
        if (c_.near_to[base + i] == next) m -= c_.near_w[base + i];
      }
      from = j;
      j = next;
    }
  }

 private:
  [[nodiscard]] std::size_t cells() const { return static_cast<std::size_t>(rows_) * p_; }
  [[nodiscard]] std::size_t at(int m, int j) const { return static_cast<std::size_t>(m) * p_ + j; }
  // The most from `to` with m buckets whose next point is not `not_next`.
  [[nodiscard]] double excluding(int m, std::int32_t to, std::int32_t not_next) const {
    const std::size_t cell = at(m, to);
    return best_next_[cell] == not_next ? second_[cell] : best_[cell];
  }

  const CoverGraph& c_;
  int rows_, p_;
  std::vector<double> best_, second_;
  std::vector<std::int32_t> best_next_, second_next_;  // a point, kFar or kEnd
  std::vector<double> row_best_;  // [m]: the most over the points, and where
  std::vector<std::int32_t> row_best_at_;
};

}  // namespace

std::unique_ptr<PrizeTable> straight_table(const CoverGraph& c, int rows) {
  return std::make_unique<StraightTable>(c, rows);
}

}  // namespace csl::ccs::lower_bound_internal
