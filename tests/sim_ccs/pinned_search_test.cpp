// The improved allocator with pinned steps on a workload of lines and sweeps (docs/CCS.md,
// "Pinned steps on lines and sweeps"): as the central CCS re-plans (the task a vehicle
// is flying, a real task, pinned first) and as a plan consensus proposer proposes (the
// flown step a pinned point of fixed cost). What saves work there must not change the
// plans.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "instances.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/local_search.h"
#include "sim/ccs/plan_consensus.h"

namespace csl::ccs {
namespace {

// 4 vehicles and 24 tasks in a 6 km square: 8 visit points, 8 visit lines (2 legs,
// 300 m-1.3 km), 8 sweeps (up to 600 m x 500 m at the default 100 m lanes).
Problem lines_and_sweeps(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0, 6000), unit(0, 1);
  const auto at = [&] { return sim::Vec2(coord(rng), coord(rng)); };
  std::vector<Agent> agents;
  for (int i = 0; i < 4; ++i) {
    const sim::Vec2 p = at();
    agents.push_back(Agent{testing::numbered('a', i), sim::Pose{p, 6.28 * unit(rng)}, 20, 150});
  }
  std::vector<Task> tasks;
  for (int i = 0; i < 8; ++i) {
    const sim::Vec2 p = at();
    tasks.push_back(Task{testing::numbered('p', i), testing::visit(p.x(), p.y())});
    sim::TaskGeometry line;
    line.kind = ir::PrimitiveKind::VisitLine;
    const sim::Vec2 first = at();
    const double angle = 6.28 * unit(rng), length = 300 + 1000 * unit(rng), bend = unit(rng) - 0.5;
    const sim::Vec2 middle = first + length / 2 * sim::Vec2(std::cos(angle), std::sin(angle));
    line.points = {first, middle,
                   middle + length / 2 * sim::Vec2(std::cos(angle + bend), std::sin(angle + bend))};
    tasks.push_back(Task{testing::numbered('l', i), std::move(line)});
    sim::TaskGeometry sweep;
    sweep.kind = ir::PrimitiveKind::SweepArea;
    const sim::Vec2 o = at();
    const double w = 200 + 400 * unit(rng), h = 150 + 350 * unit(rng), turn = 6.28 * unit(rng);
    const sim::Vec2 u(std::cos(turn), std::sin(turn)), v(-std::sin(turn), std::cos(turn));
    sweep.points = {o, o + w * u, o + w * u + h * v, o + h * v};
    tasks.push_back(Task{testing::numbered('s', i), std::move(sweep)});
  }
  return make_problem(std::move(agents), std::move(tasks));
}

// For each vehicle in order, the nearest line or sweep not taken: the task it is flying.
std::vector<int> flown_lines(const Problem& p) {
  std::vector<int> flown;
  std::vector<bool> taken(p.tasks.size(), false);
  for (const Agent& agent : p.agents) {
    int best = -1;
    for (std::size_t t = 0; t < p.tasks.size(); ++t) {
      const sim::TaskGeometry& g = p.tasks[t].geometry;
      if (taken[t] || g.kind == ir::PrimitiveKind::VisitPoint) continue;
      const double d = (g.points.front() - agent.pose.position).norm();
      if (best < 0 || d < (p.tasks[best].geometry.points.front() - agent.pose.position).norm()) {
        best = static_cast<int>(t);
      }
    }
    taken[best] = true;
    flown.push_back(best);
  }
  return flown;
}

// The Dubins model under another type: improved_allocate prepares lines and sweeps only
// for a DubinsCostModel, so through this one every price is sim::task_cost's own.
using Unprepared = testing::PricesOf<DubinsCostModel>;

TEST(PinnedSearch, AProposalPricesLinesAndSweepsPreparedAndIsTheSameToTheLastBit) {
  // Every vehicle flies a line or a sweep (a started step: where and when it ends); the
  // proposal of the rest under an evaluation budget that ends the search (5,000), with
  // the lines and sweeps prepared (the Dubins model) and not (the same model under
  // another type): the same claims, bids, makespan and total cost, bit for bit.
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Problem full = lines_and_sweeps(seed);
    const std::vector<int> flown = flown_lines(full);
    const DubinsCostModel dubins;
    auto epoch = std::make_shared<Epoch>();
    TaskBook book;
    for (std::size_t t = 0; t < full.tasks.size(); ++t) {
      if (std::find(flown.begin(), flown.end(), static_cast<int>(t)) != flown.end()) continue;
      book[full.tasks[t].id] = full.tasks[t].geometry;
      epoch->tasks.push_back(full.tasks[t].id);
    }
    std::vector<StartState> states;
    for (std::size_t a = 0; a < full.agents.size(); ++a) {
      const Agent& agent = full.agents[a];
      epoch->members.push_back(agent.id);
      const StepCost step = dubins.append(agent, agent.pose, full.tasks[flown[a]].geometry);
      StartState s;
      s.pose = agent.pose;
      s.speed = agent.speed;
      s.turn_radius = agent.turn_radius;
      s.started = true;
      s.started_end = step.end;
      s.busy_seconds = step.cost / agent.speed;
      states.push_back(s);
    }
    const LocalSearchOptions budget{.max_evaluations = 5'000};
    const Proposal prepared = propose(epoch, states, book, dubins, 0, {}, budget);
    const Proposal unprepared = propose(epoch, states, book, Unprepared{}, 0, {}, budget);
    EXPECT_EQ(prepared.makespan, unprepared.makespan) << seed;
    EXPECT_EQ(prepared.total_cost, unprepared.total_cost) << seed;
    ASSERT_EQ(prepared.claims.size(), book.size()) << seed;
    ASSERT_EQ(unprepared.claims.size(), prepared.claims.size()) << seed;
    for (std::size_t k = 0; k < prepared.claims.size(); ++k) {
      EXPECT_EQ(prepared.claims[k].task, unprepared.claims[k].task) << seed;
      EXPECT_EQ(prepared.claims[k].agent, unprepared.claims[k].agent) << seed;
      EXPECT_EQ(prepared.claims[k].bid, unprepared.claims[k].bid) << seed;
    }
  }
}

TEST(PinnedSearch, BoundsTheLegsAfterAPinnedLineOrSweepAndTakesTheSameMoves) {
  // As the central CCS re-plans: each vehicle's flown line or sweep pinned first. The
  // step-after-step bounds of lines and sweeps (travel_task_ends) hold after a pinned step
  // (its end pose is exact; no bound ever reaches back into it), so with them the search
  // takes the same moves to the same plans as without (the figures of the search before,
  // which had them only with nothing pinned; kicks bound it, not its evaluations), costing
  // far fewer candidates (48,488, 49,616 and 56,584 evaluations).
  struct Case {
    unsigned seed;
    int moves;
    double makespan;
    std::int64_t evaluations_before;
  };
  const DubinsCostModel model;
  for (const Case& c : {Case{1, 258, 795.65767843450033, 243'428},
                        Case{2, 169, 881.72676263318897, 166'738},
                        Case{3, 199, 842.51134702002719, 150'929}}) {
    const Problem p = lines_and_sweeps(c.seed);
    const std::vector<int> flown = flown_lines(p);
    TaskOrders prefixes(p.agents.size());
    for (std::size_t a = 0; a < p.agents.size(); ++a) prefixes[a] = {flown[a]};
    LocalSearchOptions options;
    options.max_evaluations = std::int64_t{1} << 60;
    options.kicks = 5;
    options.kick = LocalSearchOptions::Kick::Moves;  // the kicks of those figures
    LocalSearchStats stats;
    const Allocation a = improved_allocate(p, model, prefixes, options, &stats);
    for (std::size_t i = 0; i < p.agents.size(); ++i) {
      ASSERT_FALSE(a.plans[i].steps.empty());
      EXPECT_EQ(a.plans[i].steps.front().task, flown[i]) << c.seed;
    }
    EXPECT_EQ(stats.moves, c.moves) << c.seed;
    EXPECT_EQ(objective(a).makespan, c.makespan) << c.seed;
    EXPECT_LT(stats.evaluations, c.evaluations_before / 2) << c.seed;
  }
}

}  // namespace
}  // namespace csl::ccs
