#include "experiment/report.h"

#include <fmt/format.h>

namespace csl::experiment {
namespace {

std::string optional_seconds(const std::optional<double>& v) {
  return v ? fmt::format("{:.3f}", *v) : std::string();
}

std::string ratio_line(const char* name, const Summary& s) {
  return fmt::format("  {:<36} {:>7.4f} {:>7.4f} {:>7.4f} {:>7.4f}\n", name, s.mean, s.p95, s.max,
                     s.min);
}

}  // namespace

Table2 table2(const EngineRun& run) {
  std::vector<double> csl, allocation, flying, total, cycle_ms;
  for (const MissionRecord& m : run.missions) {
    csl.push_back(m.csl_seconds());
    allocation.push_back(m.allocation_seconds());
    flying.push_back(m.flying_seconds());
    total.push_back(m.total_seconds());
    cycle_ms.push_back(m.patch_cycle_ms);
  }
  Table2 t;
  t.missions = static_cast<int>(run.missions.size());
  t.total = summarise(total);
  const double denominator = t.total.sum > 0 ? t.total.sum : 1;
  for (auto [name, values] : {std::pair{"CSL (1)", &csl}, std::pair{"TSP (2)", &allocation},
                              std::pair{"Flying (3)", &flying}}) {
    const Summary s = summarise(*values);
    t.rows.push_back(ProcessRow{name, 100 * s.sum / denominator, s});
  }
  t.patch_cycle_ms = summarise(cycle_ms);
  return t;
}

std::string format_table2(const EngineRun& run, const Table2& t) {
  std::string s = fmt::format(
      "TABLE II  CSL performance: {} missions in {} batches, allocator {} "
      "(simulated seconds)\n",
      t.missions, run.batches.size(), run.allocator);
  s += fmt::format("  {:<11} {:>9} {:>10} {:>10}   | paper: {:>7} {:>8} {:>8}\n", "Process",
                   "Percent", "Mean (s)", "SD (s)", "Percent", "Mean", "SD");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const ProcessRow& r = t.rows[i];
    const PaperRow& p = kPaperTable2[i];
    s += fmt::format("  {:<11} {:>9.2f} {:>10.2f} {:>10.2f}   |        {:>7.2f} {:>8.2f} {:>8.2f}\n",
                     r.name, r.percent, r.seconds.mean, r.seconds.sd, p.percent, p.mean, p.sd);
  }
  s += fmt::format("  {:<11} {:>9} {:>10.2f} {:>10.2f}   |        {:>7} {:>8.2f}\n", "Total", "",
                   t.total.mean, t.total.sd, "", 3.59 + 3.01 + 384.74);
  s += fmt::format(
      "  wall clock per patch (the engine cycle that read, checked, applied, published and "
      "allocated it): mean {:.2f} ms, p95 {:.2f} ms, max {:.2f} ms; idle cycle {:.1f} us\n",
      t.patch_cycle_ms.mean, t.patch_cycle_ms.p95, t.patch_cycle_ms.max, run.idle_cycle_us);
  std::vector<double> durations;
  for (const BatchRecord& b : run.batches) durations.push_back(b.end - b.start);
  const Summary batches = summarise(durations);
  s += fmt::format("  batch duration (start to last mission done): mean {:.1f} s, sd {:.1f} s, "
                   "sum {:.0f} s\n",
                   batches.mean, batches.sd, batches.sum);
  s += fmt::format("  run: {} cycles, {:.0f} simulated s, {:.2f} wall s\n", run.cycles,
                   run.simulated_seconds, run.wall_seconds);
  return s;
}

std::string format_quality(const QualitySummary& q, int headings, const std::string& source) {
  std::string s = fmt::format(
      "ALLOCATION QUALITY  {} batches ({}): completion time (makespan) ratios\n", q.batches,
      source);
  s += fmt::format("  {:<36} {:>7} {:>7} {:>7} {:>7}\n", "ratio", "mean", "p95", "worst", "best");
  s += ratio_line("greedy   / fleet-model optimum", q.greedy.to_fleet_optimum);
  s += ratio_line("improved / fleet-model optimum", q.improved.to_fleet_optimum);
  const std::string exact = fmt::format("exact Dubins (H={})", headings);
  s += ratio_line(("greedy   / " + exact).c_str(), q.greedy.to_exact);
  s += ratio_line(("improved / " + exact).c_str(), q.improved.to_exact);
  s += ratio_line(("distributed / " + exact).c_str(), q.distributed.to_exact);
  s += ratio_line("distributed / fleet-model optimum", q.distributed.to_fleet_optimum);
  s += ratio_line("greedy   / point-mass optimum", q.greedy.to_point_mass);
  s += ratio_line("improved / point-mass optimum", q.improved.to_point_mass);
  s += ratio_line(("greedy   / " + exact + ", equal terms").c_str(), q.greedy.equal_terms);
  s += ratio_line(("improved / " + exact + ", equal terms").c_str(), q.improved.equal_terms);
  s += fmt::format(
      "  compute per batch (ms, mean / max): greedy {:.3f} / {:.3f}, improved {:.3f} / {:.3f}, "
      "exact Dubins {:.1f} / {:.1f}, fleet optimum {:.2f} / {:.2f}\n",
      q.greedy.compute_ms.mean, q.greedy.compute_ms.max, q.improved.compute_ms.mean,
      q.improved.compute_ms.max, q.exact_ms.mean, q.exact_ms.max, q.fleet_optimum_ms.mean,
      q.fleet_optimum_ms.max);
  s += fmt::format(
      "  distributed protocol ({:.0f}% loss, latency {} rounds): rounds per batch mean {:.1f}, "
      "max {:.0f}; messages per batch mean {:.0f}, max {:.0f}; not converged in {}\n",
      100 * q.loss, q.latency_rounds, q.distributed_rounds.mean, q.distributed_rounds.max,
      q.distributed_messages.mean, q.distributed_messages.max, q.distributed_unconverged);
  s += fmt::format("  improved better than greedy in {} of {} batches", q.improved_better,
                   q.batches);
  if (q.unproven > 0) s += fmt::format("; fleet optimum not proven in {}", q.unproven);
  s += "\n";
  return s;
}

std::string missions_csv(const std::vector<EngineRun>& runs) {
  std::string s =
      "allocator,batch,task,mission,patch,submitted_s,published_s,assigned_s,done_s,csl_s,"
      "allocation_s,flying_s,total_s,agent,assignments,patch_cycle_ms\n";
  for (const EngineRun& run : runs) {
    for (const MissionRecord& m : run.missions) {
      s += fmt::format("{},{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{:.3f}\n",
                       run.allocator, m.batch + 1, m.task, m.mission, m.patch, m.submitted,
                       m.published, m.assigned, m.done, m.csl_seconds(), m.allocation_seconds(),
                       m.flying_seconds(), m.total_seconds(), m.agent, m.assignments,
                       m.patch_cycle_ms);
    }
  }
  return s;
}

std::string batches_csv(const std::vector<EngineRun>& runs) {
  std::string s = "allocator,batch,missions,start_s,end_s,duration_s\n";
  for (const EngineRun& run : runs) {
    for (const BatchRecord& b : run.batches) {
      s += fmt::format("{},{},{},{:.2f},{:.2f},{:.2f}\n", run.allocator, b.batch + 1,
                       b.problem.problem.tasks.size(), b.start, b.end, b.end - b.start);
    }
  }
  return s;
}

std::string points_csv(const std::vector<BatchProblem>& problems, const sim::LocalFrame& frame) {
  std::string s = "seed,batch,task,lat,lon,x_m,y_m\n";
  for (const BatchProblem& b : problems) {
    for (const ccs::Task& t : b.problem.tasks) {
      if (t.geometry.points.empty()) continue;
      const sim::Vec2& p = t.geometry.points.front();
      const sim::GeoPosition g = frame.to_geo(p);
      s += fmt::format("{},{},{},{:.9f},{:.9f},{:.6f},{:.6f}\n", b.seed, b.batch + 1, t.id, g.lat, g.lon,
                       p.x(), p.y());
    }
  }
  return s;
}

std::string starts_csv(const std::vector<BatchProblem>& problems, const sim::LocalFrame& frame) {
  std::string s =
      "seed,batch,vehicle,lat,lon,x_m,y_m,heading_rad,yaw_deg,speed_m_s,turn_radius_m\n";
  for (const BatchProblem& b : problems) {
    for (const ccs::Agent& a : b.problem.agents) {
      const sim::GeoPosition g = frame.to_geo(a.pose.position);
      s += fmt::format("{},{},{},{:.9f},{:.9f},{:.6f},{:.6f},{:.9f},{:.6f},{},{}\n", b.seed, b.batch + 1,
                       a.id, g.lat, g.lon, a.pose.position.x(), a.pose.position.y(),
                       a.pose.heading, sim::yaw_degrees_from_heading(a.pose.heading), a.speed,
                       a.turn_radius);
    }
  }
  return s;
}

std::string quality_csv(const std::vector<QualityRow>& rows) {
  std::string s =
      "batch,tasks,greedy_s,improved_s,fleet_optimum_s,fleet_optimum_proven,exact_dubins_s,"
      "point_mass_s,greedy_grid_s,improved_grid_s,greedy_ms,improved_ms,exact_ms,"
      "fleet_optimum_ms,distributed_s,distributed_converged,distributed_rounds,"
      "distributed_messages,distributed_lost\n";
  for (const QualityRow& r : rows) {
    s += fmt::format("{},{},{:.3f},{:.3f},{},{},{},{},{:.3f},{:.3f},{:.4f},{:.4f},{:.3f},{:.3f},"
                     "{:.3f},{},{},{},{}\n",
                     r.batch + 1, r.tasks, r.greedy.makespan, r.improved.makespan,
                     optional_seconds(r.fleet_optimum), r.fleet_optimum_proven ? 1 : 0,
                     optional_seconds(r.exact_dubins), optional_seconds(r.exact_point_mass),
                     r.greedy.grid_makespan, r.improved.grid_makespan, r.greedy.compute_ms,
                     r.improved.compute_ms, r.exact_ms, r.fleet_optimum_ms,
                     r.distributed.allocation.makespan, r.distributed.converged ? 1 : 0,
                     r.distributed.rounds, r.distributed.messages, r.distributed.lost);
  }
  return s;
}

}  // namespace csl::experiment
