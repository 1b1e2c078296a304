// The local search's ruin and recreate (local_search_state.h; docs/CCS.md, "The improved
// allocator at scale"): strings of nearby tasks removed from a few plans and put back one
// by one where they cost least, after slack induction by string removals (SISR,
// Christiaens and Vanden Berghe, Transportation Science 2020), with the makespan in the
// insertion's price.
#include "sim/ccs/local_search_state.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace csl::ccs::local_search_internal {

namespace {

// A price per metre past the makespan, against a metre of route: an insertion that makes
// a plan the longest pays for it tenfold, so tasks go where there is slack.
constexpr double kPastMakespanWeight = 10;
// Positions priced on straight lines, of which the best few are priced by the model.
constexpr int kShortlist = 8;
// One position in this many is skipped (SISR's blinks: 0.01), so that a task is not always
// put back where it was.
constexpr std::uint32_t kBlinkOneIn = 100;

}  // namespace

void LocalSearch::prepare_ruin() {
  if (!adjacent_.empty() || tasks_ == 0) return;
  centres_.resize(tasks_);
  for (int t = 0; t < tasks_; ++t) {
    const std::vector<sim::Vec2>& points = problem_.tasks[t].geometry.points;
    centres_[t] = points.empty() ? sim::Vec2(0, 0) : points.front();
  }
  // Enough neighbours to find a few plans to ruin: the strings come from distinct plans.
  const int k = std::min(tasks_ - 1, std::max(4 * options_.ruin_tasks, 2 * options_.neighbours));
  adjacent_.assign(tasks_, {});
  std::vector<int> order(tasks_);
  for (int i = 0; i < tasks_; ++i) {
    for (int j = 0; j < tasks_; ++j) order[j] = j;
    std::swap(order[i], order.back());  // i itself last: not among its neighbours
    std::partial_sort(order.begin(), order.begin() + k, order.end() - 1, [&](int x, int y) {
      const double dx = (centres_[x] - centres_[i]).squaredNorm();
      const double dy = (centres_[y] - centres_[i]).squaredNorm();
      return dx < dy || (dx == dy && x < y);
    });
    adjacent_[i].assign(order.begin(), order.begin() + k);
  }
}

int LocalSearch::movable_end(int a) const {
  const int n = size(a);
  return n > 0 && never_ends(problem_.tasks[orders_[a][n - 1]].geometry.kind) ? n - 1 : n;
}

bool LocalSearch::ruin_and_recreate(std::mt19937& rng) {
  prepare_ruin();
  // SISR's string sizes: the mean route, at most ruin_string; as many strings as make
  // ruin_tasks removed on average.
  int routes = 0, steps = 0;
  for (int a = 0; a < agents_; ++a) {
    const int n = movable(a);
    if (n > 0) {
      ++routes;
      steps += n;
    }
  }
  if (routes == 0 || agents_ < 2) return false;
  const int longest_string = std::max(1, std::min(options_.ruin_string, steps / routes));
  const int most_strings =
      std::max(1, static_cast<int>(4.0 * options_.ruin_tasks / (1 + longest_string)) - 1);
  const int strings = 1 + static_cast<int>(rng() % most_strings);
  // The seed: every other step a task of the longest plan (only a step that changes it
  // can lower the makespan), else any task.
  int seed = -1;
  refresh();
  const int longest = longest_[0].first;
  const bool from_longest = rng() % 2 == 0 && longest >= 0 &&
                            movable_end(longest) > pinned_[longest];
  for (int tries = 0; tries < 4 * tasks_ && seed < 0; ++tries) {
    const int t =
        from_longest
            ? orders_[longest][pinned_[longest] +
                               static_cast<int>(rng() % (movable_end(longest) - pinned_[longest]))]
            : static_cast<int>(rng() % tasks_);
    const auto [a, k] = where_[t];
    if (a >= 0 && k >= pinned_[a] && k < movable_end(a)) seed = t;
  }
  if (seed < 0) return false;
  removed_.clear();
  std::vector<int> ruined;
  std::vector<std::uint8_t> is_ruined(agents_, 0);
  for (int c = -1; c < static_cast<int>(adjacent_[seed].size()); ++c) {
    if (static_cast<int>(ruined.size()) >= strings) break;
    const int t = c < 0 ? seed : adjacent_[seed][c];
    const auto [a, k] = where_[t];
    if (a < 0 || is_ruined[a] || k < pinned_[a] || k >= movable_end(a)) continue;
    const int first = pinned_[a], end = movable_end(a);
    const int length = 1 + static_cast<int>(rng() % std::min(longest_string, end - first));
    int start = k - static_cast<int>(rng() % length);
    start = std::clamp(start, first, end - length);
    is_ruined[a] = 1;
    ruined.push_back(a);
    std::vector<int>& order = orders_[a];
    removed_.insert(removed_.end(), order.begin() + start, order.begin() + start + length);
    order.erase(order.begin() + start, order.begin() + start + length);
  }
  for (const int t : removed_) where_[t] = {-1, 0};
  for (const int a : ruined) rebuild(a);
  std::shuffle(removed_.begin(), removed_.end(), rng);
  for (const int t : removed_) insert_cheapest(t, rng);
  return true;
}

void LocalSearch::insert_cheapest(int task, std::mt19937& rng) {
  const double makespan = current().makespan;
  // The price of a plan growing by `delta` metres to `metres`: the metres, and past the
  // makespan kPastMakespanWeight times the metres past it.
  const auto price = [&](int b, double delta) {
    const double past = values_[b].cost + delta - makespan * problem_.agents[b].speed;
    return delta + (past > 0 ? kPastMakespanWeight * past : 0.0);
  };
  struct Position {
    double price;
    int plan, at;
  };
  std::array<Position, kShortlist> shortlist{};
  int listed = 0;
  const sim::Vec2& centre = centres_[task];
  for (int b = 0; b < agents_; ++b) {
    const int end = movable_end(b);
    for (int j = pinned_[b]; j <= end; ++j) {
      if (rng() % kBlinkOneIn == 0) continue;
      const sim::Vec2& from = poses_[b][j].position;
      double delta = (centre - from).norm();
      if (j < size(b)) {
        const sim::Vec2& next = centres_[orders_[b][j]];
        delta += (next - centre).norm() - (next - from).norm();
      }
      const Position p{price(b, delta), b, j};
      if (listed < kShortlist) {
        shortlist[listed++] = p;
      } else if (p.price < shortlist[kShortlist - 1].price) {
        shortlist[kShortlist - 1] = p;
      } else {
        continue;
      }
      for (int m = listed - 1; m > 0 && shortlist[m].price < shortlist[m - 1].price; --m) {
        std::swap(shortlist[m], shortlist[m - 1]);
      }
    }
  }
  // Every position blinked: the end of the first plan that can take it (the plan the task
  // came from can).
  if (listed == 0) {
    for (int b = 0; b < agents_ && listed == 0; ++b) {
      if (movable_end(b) >= pinned_[b]) shortlist[listed++] = {0, b, movable_end(b)};
    }
  }
  // The model's price of the best few: the step into the task and the one after it (the
  // rest of the plan as it was; rebuild costs it exactly once the task is in).
  int best = 0;
  double best_price = 0;
  for (int m = 0; m < listed; ++m) {
    const auto [unused, b, j] = shortlist[m];
    const Agent& agent = problem_.agents[b];
    const StepCost into = model_.append(agent, poses_[b][j], problem_.tasks[task].geometry);
    ++stats_.evaluations;
    double delta = into.cost;
    if (j < size(b)) {
      delta += model_.append(agent, into.end, problem_.tasks[orders_[b][j]].geometry).cost -
               (cumulative_[b][j + 1] - cumulative_[b][j]);
      ++stats_.evaluations;
    }
    const double p = price(b, delta);
    if (m == 0 || p < best_price) {
      best = m;
      best_price = p;
    }
  }
  const int b = shortlist[best].plan;
  orders_[b].insert(orders_[b].begin() + shortlist[best].at, task);
  rebuild(b);
}

}  // namespace csl::ccs::local_search_internal
