#include "experiment/quality.h"

#include <algorithm>
#include <chrono>

#include "sim/ccs/distributed.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/exact.h"
#include "sim/ccs/exact_dubins.h"
#include "sim/ccs/fleet_optimum.h"
#include "sim/ccs/greedy.h"
#include "sim/ccs/local_search.h"

namespace csl::experiment {
namespace {

using Clock = std::chrono::steady_clock;

double milliseconds(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

ccs::Problem batch_problem(const std::vector<ccs::Agent>& agents, const Batch& batch) {
  std::vector<ccs::Task> tasks;
  for (const Arrival& a : batch.arrivals) {
    sim::TaskGeometry g;
    g.kind = ir::PrimitiveKind::VisitPoint;
    g.points = {a.point};
    tasks.push_back(ccs::Task{a.task, g});
  }
  return ccs::make_problem(agents, std::move(tasks));
}

AllocatorOutcome outcome(const ccs::Problem& p, ccs::AllocatorKind kind, int headings) {
  const ccs::DubinsCostModel dubins;
  const ccs::HeadingGridDubinsCostModel grid(headings);
  AllocatorOutcome o;
  const Clock::time_point start = Clock::now();
  const ccs::Allocation a = ccs::allocate(kind, p, dubins);
  o.compute_ms = milliseconds(start);
  const ccs::Objective obj = ccs::objective(a);
  o.makespan = obj.makespan;
  o.total_metres = obj.total_cost;
  o.grid_makespan = ccs::objective(ccs::allocate(kind, p, grid)).makespan;
  return o;
}

DistributedOutcome distributed(const BatchProblem& bp, const QualityOptions& options) {
  const ccs::Problem& p = bp.problem;
  const ccs::DubinsCostModel dubins;
  ccs::TaskBook book;
  for (const ccs::Task& t : p.tasks) book[t.id] = t.geometry;
  ccs::NetworkOptions network = options.network;
  network.seed += bp.seed * 1000 + static_cast<std::uint64_t>(bp.batch);
  DistributedOutcome o;
  const Clock::time_point start = Clock::now();
  ccs::DistributedCcs run(book, dubins, p.agents, options.protocol, network);
  o.converged = run.run_until_converged(options.max_rounds);
  o.allocation.compute_ms = milliseconds(start);
  o.rounds = run.round();
  o.messages = run.network().sent();
  o.lost = run.network().lost();
  const auto plans = run.plans();
  ccs::TaskOrders orders(p.agents.size());
  for (std::size_t a = 0; a < p.agents.size(); ++a) {
    const auto it = plans.find(p.agents[a].id);
    if (it == plans.end()) continue;
    for (const std::string& id : it->second) {
      const auto t = std::lower_bound(p.tasks.begin(), p.tasks.end(), id,
                                      [](const ccs::Task& x, const std::string& v) { return x.id < v; });
      if (t != p.tasks.end() && t->id == id) orders[a].push_back(static_cast<int>(t - p.tasks.begin()));
    }
  }
  const ccs::Objective obj = ccs::objective(ccs::cost_orders(p, dubins, orders));
  o.allocation.makespan = obj.makespan;
  o.allocation.total_metres = obj.total_cost;
  return o;
}

}  // namespace

std::vector<BatchProblem> chained_problems(const Workload& workload) {
  std::vector<ccs::Agent> agents;
  for (const StartVehicle& v : workload.vehicles) {
    agents.push_back(ccs::Agent{v.id, v.pose, workload.options.speed, workload.options.turn_radius});
  }
  const ccs::DubinsCostModel model;
  std::vector<BatchProblem> out;
  for (const Batch& batch : workload.batches) {
    BatchProblem bp{batch.index, batch_problem(agents, batch), workload.options.seed};
    agents = bp.problem.agents;  // sorted by id, as the plans are
    const ccs::Allocation a = ccs::greedy_allocate(bp.problem, model);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (!a.plans[i].steps.empty()) agents[i].pose = a.plans[i].steps.back().end;
    }
    out.push_back(std::move(bp));
  }
  return out;
}

std::vector<QualityRow> run_quality(const std::vector<BatchProblem>& problems,
                                    const QualityOptions& options,
                                    const std::function<void(int, int)>& progress) {
  std::vector<QualityRow> rows;
  for (const BatchProblem& bp : problems) {
    QualityRow r;
    r.batch = bp.batch;
    r.tasks = static_cast<int>(bp.problem.tasks.size());
    r.greedy = outcome(bp.problem, ccs::AllocatorKind::Greedy, options.headings);
    r.improved = outcome(bp.problem, ccs::AllocatorKind::Improved, options.headings);
    r.distributed = distributed(bp, options);
    Clock::time_point start = Clock::now();
    const ccs::FleetOptimum best = ccs::fleet_optimum(bp.problem, ccs::DubinsCostModel(), r.improved.makespan);
    r.fleet_optimum_ms = milliseconds(start);
    if (best.proven) r.fleet_optimum = best.makespan;
    r.fleet_optimum_proven = best.proven;
    start = Clock::now();
    if (const auto exact = ccs::exact_dubins(bp.problem, options.headings)) {
      r.exact_dubins = ccs::objective(*exact).makespan;
    }
    r.exact_ms = milliseconds(start);
    if (const auto pm = ccs::exact_point_mass(bp.problem)) {
      r.exact_point_mass = ccs::objective(*pm).makespan;
    }
    rows.push_back(r);
    if (progress) progress(static_cast<int>(rows.size()), static_cast<int>(problems.size()));
  }
  return rows;
}

QualitySummary summarise_quality(const std::vector<QualityRow>& rows,
                                 const QualityOptions& options) {
  struct Columns {
    std::vector<double> fleet, exact, pm, equal, ms;
  } g, i, d;
  std::vector<double> exact_ms, fleet_ms, rounds, messages;
  QualitySummary s;
  s.loss = options.network.loss;
  s.latency_rounds = options.network.latency_rounds;
  for (const QualityRow& r : rows) {
    if (r.tasks == 0 || !r.exact_dubins || !r.exact_point_mass || *r.exact_dubins <= 0) continue;
    ++s.batches;
    if (!r.fleet_optimum_proven) ++s.unproven;
    for (auto [o, c] : {std::pair{&r.greedy, &g}, std::pair{&r.improved, &i}}) {
      if (r.fleet_optimum) c->fleet.push_back(o->makespan / *r.fleet_optimum);
      c->exact.push_back(o->makespan / *r.exact_dubins);
      c->pm.push_back(o->makespan / *r.exact_point_mass);
      c->equal.push_back(o->grid_makespan / *r.exact_dubins);
      c->ms.push_back(o->compute_ms);
    }
    if (r.distributed.converged) {
      const AllocatorOutcome& o = r.distributed.allocation;
      if (r.fleet_optimum) d.fleet.push_back(o.makespan / *r.fleet_optimum);
      d.exact.push_back(o.makespan / *r.exact_dubins);
      d.pm.push_back(o.makespan / *r.exact_point_mass);
      d.ms.push_back(o.compute_ms);
      rounds.push_back(r.distributed.rounds);
      messages.push_back(static_cast<double>(r.distributed.messages));
    } else {
      ++s.distributed_unconverged;
    }
    exact_ms.push_back(r.exact_ms);
    fleet_ms.push_back(r.fleet_optimum_ms);
    if (r.improved.makespan < r.greedy.makespan * (1 - 1e-9)) ++s.improved_better;
  }
  for (auto [c, out] :
       {std::pair{&g, &s.greedy}, std::pair{&i, &s.improved}, std::pair{&d, &s.distributed}}) {
    out->to_fleet_optimum = summarise(c->fleet);
    out->to_exact = summarise(c->exact);
    out->to_point_mass = summarise(c->pm);
    out->equal_terms = summarise(c->equal);
    out->compute_ms = summarise(c->ms);
  }
  s.distributed_rounds = summarise(rounds);
  s.distributed_messages = summarise(messages);
  s.exact_ms = summarise(exact_ms);
  s.fleet_optimum_ms = summarise(fleet_ms);
  return s;
}

}  // namespace csl::experiment
