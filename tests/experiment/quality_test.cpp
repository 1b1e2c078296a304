#include "experiment/quality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>

#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/local_search.h"

namespace csl::experiment {
namespace {

// Every assignment and every order (the plans split one permutation), by brute force.
double brute_force(const ccs::Problem& p, const ccs::CostModel& model) {
  const int n = static_cast<int>(p.tasks.size());
  const int agents = static_cast<int>(p.agents.size());
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  ccs::TaskOrders orders(agents);
  std::function<void(int, int)> split = [&](int a, int from) {
    if (a == agents - 1) {
      orders[a].assign(perm.begin() + from, perm.end());
      best = std::min(best, ccs::objective(ccs::cost_orders(p, model, orders)).makespan);
      return;
    }
    for (int to = from; to <= n; ++to) {
      orders[a].assign(perm.begin() + from, perm.begin() + to);
      split(a + 1, to);
    }
  };
  do {
    split(0, 0);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(FleetOptimum, EqualsBruteForce) {
  WorkloadOptions o;
  o.seed = 5;
  o.batches = 12;
  const ccs::DubinsCostModel model;
  int checked = 0;
  for (const BatchProblem& bp : chained_problems(generate_workload(o))) {
    if (bp.problem.tasks.empty() || bp.problem.tasks.size() > 6) continue;
    const double greedy = ccs::objective(ccs::allocate(ccs::AllocatorKind::Greedy, bp.problem, model)).makespan;
    const ccs::FleetOptimum best = ccs::fleet_optimum(bp.problem, model, greedy);
    ASSERT_TRUE(best.proven);
    EXPECT_NEAR(best.makespan, brute_force(bp.problem, model), 1e-6) << "batch " << bp.batch;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

QualityOptions headings(int h, double loss = 0) {
  QualityOptions q;
  q.headings = h;
  q.network.loss = loss;
  return q;
}

TEST(Quality, InvariantsOnEveryBatch) {
  WorkloadOptions o;
  o.seed = 3;
  o.batches = 10;
  const std::vector<QualityRow> rows = run_quality(chained_problems(generate_workload(o)), headings(8));
  ASSERT_EQ(rows.size(), 10u);
  int checked = 0;
  for (const QualityRow& r : rows) {
    if (r.tasks == 0) continue;
    ++checked;
    ASSERT_TRUE(r.fleet_optimum && r.exact_dubins && r.exact_point_mass);
    const double eps = 1e-9 * r.greedy.makespan;
    EXPECT_LE(r.improved.makespan, r.greedy.makespan + eps);          // improved never worse
    EXPECT_LE(*r.fleet_optimum, r.improved.makespan + eps);           // the optimum never worse
    EXPECT_LE(*r.exact_dubins, r.greedy.grid_makespan + eps);         // ... on equal terms
    EXPECT_LE(*r.exact_dubins, r.improved.grid_makespan + eps);
    EXPECT_LE(*r.exact_point_mass, *r.exact_dubins + eps);            // straight lines: a bound
    EXPECT_LE(*r.exact_point_mass, *r.fleet_optimum + eps);
    EXPECT_TRUE(r.distributed.converged);
    EXPECT_LE(*r.fleet_optimum, r.distributed.allocation.makespan + eps);
  }
  EXPECT_GE(checked, 5);  // the invariants were checked on batches that have tasks
  const QualitySummary s = summarise_quality(rows);
  EXPECT_GE(s.greedy.to_fleet_optimum.min, 1 - 1e-9);
  EXPECT_GE(s.improved.to_fleet_optimum.min, 1 - 1e-9);
  EXPECT_LE(s.improved.to_fleet_optimum.mean, s.greedy.to_fleet_optimum.mean + 1e-12);
  EXPECT_GE(s.greedy.equal_terms.min, 1 - 1e-9);
}

// The targets on the paper's workload: improved within 2 % of the exact optimum on
// average and 10 % at worst. The time per batch (target 10 ms) is a benchmark figure
// (`cslexp quality`, docs/PERFORMANCE.md), not asserted here: a loaded machine would fail it.
TEST(Quality, ImprovedMeetsTheTargets) {
  WorkloadOptions o;
  o.seed = 1;
  const QualitySummary s =
      summarise_quality(run_quality(chained_problems(generate_workload(o)), headings(16)));
  EXPECT_LE(s.improved.to_fleet_optimum.mean, 1.02);
  EXPECT_LE(s.improved.to_fleet_optimum.max, 1.10);
  EXPECT_LE(s.improved.to_exact.mean, 1.02);
  EXPECT_LE(s.improved.to_exact.max, 1.10);
}

// Issue 15's targets for the distributed protocol (plan consensus), with and without 30 %
// message loss: within 2 % of the exact Dubins optimum on average and 10 % at worst,
// converged within 40 rounds (10 s of 4 Hz cycles) in every batch.
TEST(Quality, DistributedMeetsTheTargetsWithAndWithoutLoss) {
  WorkloadOptions o;
  o.seed = 2;
  o.batches = 16;  // half the paper's, to keep the test short
  const std::vector<BatchProblem> problems = chained_problems(generate_workload(o));
  for (double loss : {0.0, 0.3}) {
    const QualityOptions q = headings(16, loss);
    const QualitySummary s = summarise_quality(run_quality(problems, q), q);
    EXPECT_EQ(s.distributed_unconverged, 0) << loss;
    EXPECT_LE(s.distributed.to_exact.mean, 1.02) << loss;
    EXPECT_LE(s.distributed.to_exact.max, 1.10) << loss;
    EXPECT_LE(s.distributed_rounds.max, 40) << loss;
    EXPECT_GT(s.distributed_messages.mean, 0) << loss;
  }
}

}  // namespace
}  // namespace csl::experiment
