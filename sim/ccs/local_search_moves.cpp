// The local search's descent and neighbourhoods (local_search_state.h, local_search.h).
#include "sim/ccs/local_search_state.h"

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

namespace csl::ccs::local_search_internal {

void LocalSearch::descend() {
  const bool large = tasks_ > options_.candidate_list_above;
  for (int pass = 0; pass < options_.max_passes && !exhausted(); ++pass) {
    ++stats_.passes;
    scan_.swap(changed_);  // the plans changed since the last pass; none changed in this one
    changed_.assign(agents_, 0);
    bool improved = large && longest_plan_moves();
    improved = segment_moves() || improved;
    improved = swaps() || improved;
    improved = two_opt() || improved;
    improved = tail_exchanges() || improved;
    if (!improved) break;
  }
}

bool LocalSearch::longest_plan_moves() {
  bool any = false;
  while (!exhausted()) {
    refresh();
    const int a = longest_[0].first;
    if (a < 0 || !improve_plan(a)) break;
    any = true;
  }
  return any;
}

bool LocalSearch::improve_plan(int a) {
  for (int i = pinned_[a]; i < size(a) && !out_of_time(); ++i) {
    for (int length = 1; length <= options_.max_segment && i + length <= size(a); ++length) {
      for (int reversed = 0; reversed < (length > 1 ? 2 : 1); ++reversed) {
        if (move_segment(a, i, length, reversed == 1)) return true;
      }
    }
    for (int j = i + 2; j < size(a); ++j) {
      if (hopeless_reversal(a, i, j)) continue;
      candidate_a_ = orders_[a];
      std::reverse(candidate_a_.begin() + i, candidate_a_.begin() + j + 1);
      if (offer(a, candidate_a_, i, -1, candidate_b_, 0)) return true;
    }
  }
  for (int b = 0; b < agents_ && !out_of_time(); ++b) {
    if (b == a) continue;
    for (int i = pinned_[a]; i < size(a); ++i) {
      for (int j = pinned_[b]; j < size(b); ++j) {
        if (!near(orders_[a][i], orders_[b][j]) || hopeless_swap(a, i, b, j)) continue;
        candidate_a_ = orders_[a];
        candidate_b_ = orders_[b];
        std::swap(candidate_a_[i], candidate_b_[j]);
        if (offer(a, candidate_a_, i, b, candidate_b_, j)) return true;
      }
    }
    if (hopeless_pair(a, b)) continue;
    int i = pinned_[a], j = pinned_[b];
    if (exchange_tails_from(a, b, i, j)) return true;
  }
  return false;
}

bool LocalSearch::exchange_tails_from(int a, int b, int& i, int& j) {
  const int na = size(a), nb = size(b);
  if (points_.empty()) {  // no O(1) bounds: every candidate is offered
    for (; i <= na; ++i, j = pinned_[b]) {
      for (; j <= nb; ++j) {
        if (!(i == na && j == nb) && exchange_tails(a, i, b, j)) return true;
      }
    }
    return false;
  }
  const HopelessTest hopeless_ab = hopeless_test(a, b);
  const std::vector<int>& oa = orders_[a];
  const std::vector<int>& ob = orders_[b];
  for (; i <= na; ++i, j = pinned_[b]) {
    if (std::apply(hopeless_ab, cut_bounds(a, i, b))) continue;
    // tail_bound(a, i, b, j) and tail_bound(b, j, a, i), the same sums with what depends
    // on i alone read once (2 % of the search's instructions at 100 x 10 against calling
    // it): decided in O(1), before the candidates are built.
    const double head_a = cumulative_[a][i];
    const sim::Vec2& end_a = poses_[a][i].position;
    const double legs_a_end = legs_[a][na], legs_a_from = i < na ? legs_[a][i + 1] : 0.0;
    const sim::Vec2& first_a = i < na ? points_[oa[i]] : end_a;
    const double legs_b_end = legs_[b][nb];
    for (; j <= nb; ++j) {
      if (i == na && j == nb) continue;
      const double to_a = j == nb ? head_a
                                  : head_a + line(end_a, points_[ob[j]]) + legs_b_end -
                                        legs_[b][j + 1];
      const double to_b = i == na ? cumulative_[b][j]
                                  : cumulative_[b][j] + line(poses_[b][j].position, first_a) +
                                        legs_a_end - legs_a_from;
      if (hopeless_ab(to_a, to_b)) continue;
      if (exchange_tails(a, i, b, j)) return true;
    }
  }
  return false;
}

bool LocalSearch::exchange_tails(int a, int i, int b, int j) {
  const std::vector<int>& oa = orders_[a];
  const std::vector<int>& ob = orders_[b];
  candidate_a_.assign(oa.begin(), oa.begin() + i);
  candidate_a_.insert(candidate_a_.end(), ob.begin() + j, ob.end());
  candidate_b_.assign(ob.begin(), ob.begin() + j);
  candidate_b_.insert(candidate_b_.end(), oa.begin() + i, oa.end());
  return offer(a, candidate_a_, i, b, candidate_b_, j);
}

bool LocalSearch::near_an_active_plan(int a) const {
  for (int b = 0; b < agents_ && empty_plans_ > 0; ++b) {
    if (b != a && orders_[b].empty() && active(b)) return true;
  }
  for (int i = pinned_[a]; i < size(a); ++i) {
    for (const int u : near_list_[orders_[a][i]]) {
      const int b = where_[u].first;
      if (b >= 0 && b != a && active(b)) return true;
    }
  }
  return false;
}

bool LocalSearch::segment_moves() {
  bool any = false;
  for (int a = 0; a < agents_; ++a) {
    // An inactive plan's segments go only next to their near tasks in active plans.
    if (!near_list_.empty() && !active(a) && !near_an_active_plan(a)) continue;
    for (int i = pinned_[a]; i < size(a) && !out_of_time(); ++i) {
      for (int length = 1; length <= options_.max_segment && i + length <= size(a); ++length) {
        for (int reversed = 0; reversed < (length > 1 ? 2 : 1); ++reversed) {
          if (move_segment(a, i, length, reversed == 1)) any = true;
        }
      }
    }
  }
  return any;
}

bool LocalSearch::move_segment(int a, int i, int length, bool reversed) {
  if (i + length > size(a)) return false;  // an earlier move shortened the plan
  const std::vector<int>& order = orders_[a];
  segment_.assign(order.begin() + i, order.begin() + i + length);
  if (reversed) std::reverse(segment_.begin(), segment_.end());
  rest_.assign(order.begin(), order.begin() + i);
  rest_.insert(rest_.end(), order.begin() + i + length, order.end());
  const int rest_size = static_cast<int>(rest_.size());
  // With candidate lists, the other plans' positions next to a near task are gathered
  // from the segment's near tasks (O(k) instead of testing all O(T) positions), sorted
  // by plan then position: the order of the full scan.
  const bool listed = !near_list_.empty();
  // With them, each position's bound in O(1) before a candidate is built: the bound of
  // a without the segment, and the straight legs inside the segment.
  double rest_bound = 0, segment_legs = 0;
  if (!points_.empty()) {
    for (int k = 1; k < length; ++k) segment_legs += leg_bound(segment_[k - 1], segment_[k]);
  }
  if (listed) {
    near_positions(a);
    // cost_bound(a, rest_, i): a's first i steps, then its tail after the segment.
    if (!positions_.empty()) rest_bound = tail_bound(a, i, a, i + length);
  }
  // Within plan a (its moves with itself are scanned when it is active). With visit
  // points each position's bound in O(1) too, from rest_'s straight-leg sums.
  const auto within = [&] {
    if (!points_.empty()) {
      rest_legs_.assign(rest_size + 1, 0.0);
      for (int k = 2; k <= rest_size; ++k) {
        rest_legs_[k] = rest_legs_[k - 1] + leg_bound(rest_[k - 2], rest_[k - 1]);
      }
    }
    const HopelessTest hopeless_a = hopeless_test(a, -1);
    for (int j = pinned_[a]; j <= rest_size; ++j) {
      if (j == i && !reversed) continue;
      if (!near_empty_position(rest_, j)) continue;
      if (!points_.empty() && hopeless_a(within_bound(a, i, j, segment_legs), 0)) continue;
      spliced(candidate_a_, rest_, j);
      if (offer(a, candidate_a_, std::min(i, j), -1, candidate_b_, 0)) return true;
    }
    return false;
  };
  if (listed) {
    // positions_ holds only the plans scanned with a, by plan: the plans before a, then a
    // itself, then the plans after it, as the full scan takes them.
    std::size_t next = 0;
    HopelessTest hopeless_ab;
    int tested = -1;  // the plan hopeless_ab is of
    const auto into_plans_before = [&](int end) {
      for (; next < positions_.size() && positions_[next].first < end; ++next) {
        const auto [b, j] = positions_[next];
        if (b != tested) hopeless_ab = hopeless_test(a, tested = b);
        if (hopeless_ab(rest_bound, insertion_bound(b, j, segment_legs))) continue;
        if (insert_segment(a, i, b, j)) return true;
      }
      return false;
    };
    return into_plans_before(a) || (active(a) && within()) || into_plans_before(agents_);
  }
  for (int b = 0; b < agents_; ++b) {
    const bool pair_active = active(a) || active(b);
    if (!pair_active) continue;
    if (b == a) {
      if (within()) return true;
      continue;
    }
    for (int j = pinned_[b]; j <= size(b); ++j) {
      if (!near_position(b, j, segment_.front(), segment_.back())) continue;
      if (insert_segment(a, i, b, j)) return true;
    }
  }
  return false;
}

void LocalSearch::near_positions(int a) {
  positions_.clear();
  // Only into plans whose moves with a are scanned (active: either plan changed, or holds
  // the makespan); nothing changes between here and the scan, which returns at a move.
  const bool any_pair = active(a);
  const auto scanned = [&](int b) { return b >= 0 && b != a && (any_pair || active(b)); };
  // Sorted as one integer each, (plan, position) in its high and low halves: the pairs'
  // order, compared in one step.
  position_keys_.clear();
  const auto add = [&](int b, int j) {
    position_keys_.push_back(static_cast<std::uint64_t>(b) << 32 | static_cast<std::uint32_t>(j));
  };
  for (const int u : near_list_[segment_.front()]) {  // u, then the segment
    const auto [b, k] = where_[u];
    if (scanned(b) && k + 1 >= pinned_[b]) add(b, k + 1);
  }
  for (const int u : near_list_[segment_.back()]) {  // the segment, then u
    const auto [b, k] = where_[u];
    if (scanned(b) && k >= pinned_[b]) add(b, k);
  }
  for (int b = 0; b < agents_ && empty_plans_ > 0; ++b) {
    if (orders_[b].empty() && scanned(b)) add(b, 0);
  }
  std::sort(position_keys_.begin(), position_keys_.end());
  position_keys_.erase(std::unique(position_keys_.begin(), position_keys_.end()),
                       position_keys_.end());
  for (const std::uint64_t key : position_keys_) {
    positions_.emplace_back(static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffU));
  }
}

bool LocalSearch::insert_segment(int a, int i, int b, int j) {
  candidate_a_ = rest_;
  spliced(candidate_b_, orders_[b], j);
  return offer(a, candidate_a_, i, b, candidate_b_, j);
}

bool LocalSearch::swaps() {
  bool any = false;
  for (int a = 0; a < agents_; ++a) {
    // An inactive plan's steps swap only with their near tasks in active plans.
    if (!near_list_.empty() && !active(a) && !near_an_active_plan(a)) continue;
    for (int i = pinned_[a]; i < size(a) && !out_of_time(); ++i) {
      if (!near_list_.empty()) {
        any = listed_swaps(a, i) || any;
        continue;
      }
      for (int b = a; b < agents_; ++b) {
        if (!active(a) && !active(b)) continue;
        for (int j = b == a ? i + 1 : pinned_[b]; j < size(b) && i < size(a); ++j) {
          if (!near(orders_[a][i], orders_[b][j])) continue;
          if (b == a) {
            candidate_a_ = orders_[a];
            std::swap(candidate_a_[i], candidate_a_[j]);
            if (offer(a, candidate_a_, i, -1, candidate_b_, 0)) any = true;
            continue;
          }
          if (hopeless_swap(a, i, b, j)) continue;
          candidate_a_ = orders_[a];
          candidate_b_ = orders_[b];
          std::swap(candidate_a_[i], candidate_b_[j]);
          if (offer(a, candidate_a_, i, b, candidate_b_, j)) any = true;
        }
      }
    }
  }
  return any;
}

bool LocalSearch::listed_swaps(int a, int i) {
  bool any = false;
  std::pair<int, int> from{a, i + 1};
  bool gather = true;
  while (gather) {
    gather = false;
    positions_.clear();
    for (const int u : near_list_[orders_[a][i]]) {
      const std::pair<int, int> at = where_[u];
      if (at >= from && at.first >= 0 && at.second >= pinned_[at.first]) {
        positions_.push_back(at);
      }
    }
    std::sort(positions_.begin(), positions_.end());
    for (const auto& [b, j] : positions_) {
      if (!active(a) && !active(b)) continue;
      if (b != a && hopeless_swap(a, i, b, j)) continue;
      candidate_a_ = orders_[a];
      if (b == a) {
        std::swap(candidate_a_[i], candidate_a_[j]);
        if (!offer(a, candidate_a_, i, -1, candidate_b_, 0)) continue;
      } else {
        candidate_b_ = orders_[b];
        std::swap(candidate_a_[i], candidate_b_[j]);
        if (!offer(a, candidate_a_, i, b, candidate_b_, j)) continue;
      }
      any = true;
      from = {b, j + 1};
      gather = true;
      break;
    }
  }
  return any;
}

bool LocalSearch::two_opt() {
  bool any = false;
  for (int a = 0; a < agents_; ++a) {
    if (!active(a)) continue;
    for (int i = pinned_[a]; i < size(a) && !out_of_time(); ++i) {
      for (int j = i + 2; j < size(a); ++j) {  // runs of 2 are swaps
        if (hopeless_reversal(a, i, j)) continue;
        candidate_a_ = orders_[a];
        std::reverse(candidate_a_.begin() + i, candidate_a_.begin() + j + 1);
        if (offer(a, candidate_a_, i, -1, candidate_b_, 0)) any = true;
      }
    }
  }
  return any;
}

bool LocalSearch::tail_exchanges() {
  bool any = false;
  for (int a = 0; a < agents_; ++a) {
    for (int b = a + 1; b < agents_ && !out_of_time(); ++b) {
      if ((!active(a) && !active(b)) || hopeless_pair(a, b)) continue;
      // After a move, on from the next exchange, with the plans as they now are.
      for (int i = pinned_[a], j = pinned_[b]; exchange_tails_from(a, b, i, j); ++j) any = true;
    }
  }
  return any;
}

}  // namespace csl::ccs::local_search_internal
