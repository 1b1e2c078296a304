// The local search's perturbations between descents (local_search_state.h).
#include "sim/ccs/local_search_state.h"

#include <algorithm>
#include <random>
#include <vector>

namespace csl::ccs::local_search_internal {

bool LocalSearch::kick(std::mt19937& rng, int moves) {
  bool moved = false;
  for (int m = 0; m < moves; ++m) {
    int from = -1;
    for (int a = 0; a < agents_; ++a) {
      if (movable(a) > 0 && (from < 0 || values_[a].time > values_[from].time)) from = a;
    }
    if (from < 0 || agents_ < 2) return moved;
    if (m > 0) {  // later moves take from any plan with something to move
      std::vector<int> candidates;
      for (int a = 0; a < agents_; ++a) if (movable(a) > 0) candidates.push_back(a);
      from = candidates[rng() % candidates.size()];
    }
    int to = static_cast<int>(rng() % (agents_ - 1));
    if (to >= from) ++to;
    const int n = movable(from);
    const int length = std::min<int>(n, 1 + static_cast<int>(rng() % 2));
    const int start = pinned_[from] + static_cast<int>(rng() % (n - length + 1));
    // Before a track task that ends the target (a pinned one leaves no place at all).
    const int slots = movable_end(to) - pinned_[to] + 1;
    if (slots <= 0) continue;
    std::vector<int>& source = orders_[from];
    std::vector<int> segment(source.begin() + start, source.begin() + start + length);
    source.erase(source.begin() + start, source.begin() + start + length);
    std::vector<int>& target = orders_[to];
    const int at = pinned_[to] + static_cast<int>(rng() % slots);
    target.insert(target.begin() + at, segment.begin(), segment.end());
    rebuild(from);
    rebuild(to);
    moved = true;
  }
  return moved;
}

}  // namespace csl::ccs::local_search_internal
