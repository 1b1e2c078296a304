#include "analysis/search.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace csl::analysis {
namespace {

// Visited states, stored flat (width counters each), with the move that reached them.
class Store {
 public:
  explicit Store(std::size_t width) : width_(width) {}
  [[nodiscard]] std::size_t size() const { return parent_.size(); }
  [[nodiscard]] State at(std::size_t i) const { return State(data_.data() + i * width_, width_); }
  [[nodiscard]] std::int64_t parent(std::size_t i) const { return parent_[i]; }
  [[nodiscard]] const Move& via(std::size_t i) const { return via_[i]; }
  [[nodiscard]] std::uint64_t total(std::size_t i) const { return totals_[i]; }

  // Adds the state unless known; returns its index and whether it is new.
  std::pair<std::size_t, bool> add(const std::vector<std::uint32_t>& s, std::int64_t parent,
                                   const Move& via, std::size_t counters) {
    data_.insert(data_.end(), s.begin(), s.end());
    std::size_t index = parent_.size();
    parent_.push_back(parent);
    auto [it, fresh] = seen_.insert(index);
    if (!fresh) {
      data_.resize(data_.size() - width_);
      parent_.pop_back();
      return {*it, false};
    }
    via_.push_back(via);
    std::uint64_t sum = 0;
    for (std::size_t c = 0; c < counters; ++c) sum += s[c];
    totals_.push_back(sum);
    return {index, true};
  }

  [[nodiscard]] std::vector<Move> path_to(std::size_t i, std::int64_t stop = -1) const {
    std::vector<Move> moves;
    for (std::int64_t at_i = static_cast<std::int64_t>(i); at_i != stop && parent_[static_cast<std::size_t>(at_i)] >= 0;
         at_i = parent_[static_cast<std::size_t>(at_i)]) {
      moves.push_back(via_[static_cast<std::size_t>(at_i)]);
    }
    std::reverse(moves.begin(), moves.end());
    return moves;
  }

 private:
  struct Hash {
    const Store* store;
    std::size_t operator()(std::size_t i) const noexcept {
      std::uint64_t h = 1469598103934665603ULL;
      for (std::uint32_t v : store->at(i)) h = (h ^ v) * 1099511628211ULL;
      return static_cast<std::size_t>(h);
    }
  };
  struct Equal {
    const Store* store;
    bool operator()(std::size_t a, std::size_t b) const noexcept {
      State x = store->at(a);
      State y = store->at(b);
      return std::equal(x.begin(), x.end(), y.begin());
    }
  };
  std::size_t width_;
  std::vector<std::uint32_t> data_;
  std::vector<std::int64_t> parent_;
  std::vector<Move> via_;
  std::vector<std::uint64_t> totals_;
  std::unordered_set<std::size_t, Hash, Equal> seen_{64, Hash{this}, Equal{this}};
};

bool covers(State big, State small) {
  for (std::size_t i = 0; i < big.size(); ++i) {
    if (big[i] < small[i]) return false;
  }
  return true;
}

// Replays moves from `from`; false if some guard fails.
bool replay(const Semantics& sem, std::vector<Move> moves, std::vector<std::uint32_t> from,
            std::vector<std::uint32_t>& to) {
  std::vector<std::uint32_t> next;
  for (Move& m : moves) {
    if (!sem.apply(State(from), m, next)) return false;
    from.swap(next);
  }
  to = std::move(from);
  return true;
}

// The cycle from ancestor a to its descendant j (j covers a) can be repeated forever:
// checked by running it twice more and seeing the same growth each time.
bool pumpable(const Semantics& sem, const std::vector<Move>& cycle, State a, State j) {
  std::vector<std::uint32_t> r1;
  std::vector<std::uint32_t> r2;
  std::vector<std::uint32_t> start(j.begin(), j.end());
  if (!replay(sem, cycle, start, r1) || !replay(sem, cycle, r1, r2)) return false;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (r1[i] < j[i] || r2[i] < r1[i]) return false;
    if (r2[i] - r1[i] != r1[i] - j[i] || r1[i] - j[i] != j[i] - a[i]) {
      // A counter reset inside the cycle comes back to the same value each time.
      if (!(r1[i] == j[i] && r2[i] == r1[i])) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<Conflict> sharing_pairs(const Component& comp) {
  // By mission: the transitions taking its tokens; each pair of them shares it.
  std::map<std::pair<int, int>, std::vector<int>> shared;
  std::vector<int> takers;
  for (std::size_t m = 0; m < comp.missions.size(); ++m) {
    takers.clear();
    for (int a : comp.missions[m].input_arcs) takers.push_back(comp.arcs[static_cast<std::size_t>(a)].transition);
    std::sort(takers.begin(), takers.end());
    takers.erase(std::unique(takers.begin(), takers.end()), takers.end());
    for (std::size_t x = 0; x < takers.size(); ++x) {
      for (std::size_t y = x + 1; y < takers.size(); ++y) shared[{takers[x], takers[y]}].push_back(static_cast<int>(m));
    }
  }
  std::vector<Conflict> out;
  out.reserve(shared.size());
  for (auto& [pair, missions] : shared) out.push_back(Conflict{pair.first, pair.second, std::move(missions)});
  return out;
}

SearchResult search(const Component& comp, const SearchOptions& options) {
  const Semantics sem(comp, options.capped, options.bound);
  const std::size_t counters = comp.missions.size() * kStatusCount;
  SearchResult result;
  result.fired.assign(comp.transitions.size(), 0);
  result.token.assign(comp.missions.size(), 0);
  result.arc_held.assign(comp.arcs.size(), 0);
  result.arc_removed.assign(comp.arcs.size(), 0);
  // Pairs that share a mission (index into `pairs`, by (first, second)), and whether
  // some state enables both.
  const std::vector<Conflict> pairs = sharing_pairs(comp);
  const std::size_t transitions = comp.transitions.size();
  std::unordered_map<std::size_t, std::size_t> pair_index;  // first * transitions + second
  pair_index.reserve(pairs.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    pair_index.emplace(static_cast<std::size_t>(pairs[p].first) * transitions + static_cast<std::size_t>(pairs[p].second), p);
  }
  std::vector<char> seen_enabled(pairs.size(), 0);

  Store store(comp.width());
  const std::size_t per_state = std::max<std::size_t>(1, comp.width() + comp.transitions.size() + comp.arcs.size());
  const std::size_t budget = std::max<std::size_t>(
      1, std::min({options.state_budget, options.cell_budget / std::max<std::size_t>(1, comp.width()),
                   options.work_budget / per_state}));
  store.add(sem.initial(), -1, Move{}, counters);
  std::vector<std::uint32_t> current;
  std::vector<int> enabled;
  bool budget_hit = false;
  for (std::size_t i = 0; i < store.size() && !result.unbounded; ++i) {
    State view = store.at(i);
    current.assign(view.begin(), view.end());
    const State s(current);
    for (std::size_t m = 0; m < comp.missions.size(); ++m) {
      if (sem.total(s, static_cast<int>(m)) > 0) result.token[m] = 1;
    }
    for (std::size_t c = 0; c < counters && options.capped; ++c) {
      if (s[c] == sem.omega()) result.saw_omega = true;
    }
    for (std::size_t a = 0; a < comp.arcs.size(); ++a) {
      if (!result.arc_held[a] && sem.holds(s, comp.arcs[a])) result.arc_held[a] = 1;
    }
    enabled.clear();
    for (std::size_t t = 0; t < comp.transitions.size(); ++t) {
      if (sem.enabled(s, static_cast<int>(t))) enabled.push_back(static_cast<int>(t));
    }
    if (!pairs.empty()) {
      for (std::size_t x = 0; x < enabled.size(); ++x) {
        for (std::size_t y = x + 1; y < enabled.size(); ++y) {
          auto it = pair_index.find(static_cast<std::size_t>(enabled[x]) * transitions + static_cast<std::size_t>(enabled[y]));
          if (it != pair_index.end()) seen_enabled[it->second] = 1;
        }
      }
    }
    if (!result.deadlock && sem.stuck(s)) {
      Witness w;
      w.path = store.path_to(i);
      for (std::size_t m = 0; m < comp.missions.size(); ++m) {
        if (!comp.missions[m].input_arcs.empty() && sem.total(s, static_cast<int>(m)) > 0) {
          w.missions.push_back(static_cast<int>(m));
        }
      }
      result.deadlock = std::move(w);
    }
    sem.successors(s, [&](const Move& move, const std::vector<std::uint32_t>& next,
                          const std::vector<int>& removed) {
      if (result.unbounded) return;
      if (move.kind == MoveKind::Fire) {
        result.fired[static_cast<std::size_t>(move.index)] = 1;
        for (int a : removed) result.arc_removed[static_cast<std::size_t>(a)] = 1;
      }
      if (store.size() >= budget) {
        budget_hit = true;
        return;
      }
      auto [j, fresh] = store.add(next, static_cast<std::int64_t>(i), move, counters);
      if (!fresh || options.capped) return;
      std::int64_t a = static_cast<std::int64_t>(i);
      for (std::size_t steps = 0; a >= 0 && steps < options.ancestor_window; ++steps) {
        const auto ai = static_cast<std::size_t>(a);
        if (store.total(j) > store.total(ai) && covers(store.at(j), store.at(ai))) {
          std::vector<Move> cycle = store.path_to(j, a);
          if (pumpable(sem, cycle, store.at(ai), store.at(j))) {
            Witness w;
            w.path = store.path_to(ai);
            w.cycle = std::move(cycle);
            for (std::size_t m = 0; m < comp.missions.size(); ++m) {
              if (sem.total(store.at(j), static_cast<int>(m)) > sem.total(store.at(ai), static_cast<int>(m))) {
                w.missions.push_back(static_cast<int>(m));
              }
            }
            result.unbounded = std::move(w);
            return;
          }
        }
        a = store.parent(ai);
      }
    });
  }
  result.states = store.size();
  result.complete = !budget_hit && !result.unbounded;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (seen_enabled[p]) result.conflicts.push_back(pairs[p]);
  }
  return result;
}

}  // namespace csl::analysis
