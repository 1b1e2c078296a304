#include "experiment/experiment.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "experiment/engine_run.h"
#include "experiment/quality.h"
#include "experiment/report.h"
#include "experiment/svg.h"
#include "sim/ccs/exact.h"

namespace csl::experiment {
namespace {

namespace fs = std::filesystem;

bool write_text(const fs::path& path, const std::string& text, ExperimentResult& result,
                std::string& error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) {
    error = path.string() + ": cannot write";
    return false;
  }
  result.files.push_back(path.string());
  return true;
}

const BatchRecord* example_batch(const EngineRun& run, std::optional<int> wanted) {
  const BatchRecord* best = nullptr;
  for (const BatchRecord& b : run.batches) {
    if (wanted) {
      if (b.batch + 1 == *wanted) return &b;
      continue;
    }
    if (!best || b.problem.problem.tasks.size() > best->problem.problem.tasks.size()) best = &b;
  }
  return best;
}

TrajectoryFigure figure13(const EngineRun& run, const BatchRecord& batch, double side) {
  const ccs::Problem& p = batch.problem.problem;
  TrajectoryFigure f;
  f.side = side;
  f.title = fmt::format("Batch {} ({} visit points, allocator {}): flown vs point-mass optimum",
                        batch.batch + 1, p.tasks.size(), run.allocator);
  const std::optional<ccs::Allocation> optimum = ccs::exact_point_mass(p);
  for (std::size_t a = 0; a < p.agents.size(); ++a) {
    FigureVehicle v;
    v.id = p.agents[a].id;
    v.start = p.agents[a].pose;
    for (const VehicleTrack& t : run.tracks) {
      if (t.vehicle != v.id) continue;
      v.flown.push_back(v.start.position);
      for (const TrackSample& s : t.samples) {
        if (s.time > batch.start && s.time <= batch.end) v.flown.push_back(s.position);
      }
    }
    v.optimal_route.push_back(v.start.position);
    if (optimum) {
      for (const ccs::PlanStep& s : optimum->plans[a].steps) {
        v.optimal_route.push_back(p.tasks[s.task].geometry.points.front());
      }
    }
    f.vehicles.push_back(std::move(v));
  }
  for (const ccs::Task& t : p.tasks) f.points.push_back(FigurePoint{t.id, t.geometry.points.front()});
  return f;
}

std::vector<BatchProblem> pooled_problems(const ExperimentOptions& o) {
  std::vector<BatchProblem> all;
  for (int k = 0; k < std::max(1, o.seeds); ++k) {
    WorkloadOptions w = o.workload;
    w.seed += static_cast<std::uint64_t>(k);
    for (BatchProblem& p : chained_problems(generate_workload(w))) all.push_back(std::move(p));
  }
  return all;
}

}  // namespace

std::optional<ExperimentResult> run_experiment(const ExperimentOptions& o, std::string& error) {
  const fs::path out(o.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    error = out.string() + ": cannot create: " + ec.message();
    return std::nullopt;
  }
  auto say = [&](const std::string& line) {
    if (o.progress) o.progress(line);
  };
  ExperimentResult result;
  const Workload workload = generate_workload(o.workload);
  std::string report = fmt::format(
      "CSL experiment (paper section V): seed {}, {} batches, {} vehicles, {:.0f} km x {:.0f} km, "
      "p = {} per second for {:.0f} s per batch; {} missions\n\n",
      o.workload.seed, o.workload.batches, o.workload.vehicles, o.workload.side / 1000,
      o.workload.side / 1000, o.workload.probability, o.workload.batch_seconds,
      workload.missions());
  std::vector<EngineRun> runs;
  std::vector<BatchProblem> problems;
  std::string source;
  if (o.engine) {
    // The engine writes its journal and output documents on every eventful cycle; on a
    // disk file system the renames dominate the run (ext4 flushes on rename), so by default
    // the runs live in memory (/dev/shm) and are removed afterwards.
    const bool scratch = o.work_dir.empty();
    const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path(ec);
    const fs::path work = scratch ? base / fmt::format("cslexp-{}-{}", o.workload.seed, ::getpid())
                                  : fs::path(o.work_dir);
    struct Cleanup {
      fs::path dir;
      ~Cleanup() {
        std::error_code ignored;
        if (!dir.empty()) fs::remove_all(dir, ignored);
      }
    } cleanup{scratch ? work : fs::path()};
    const std::vector<RunKind> kinds =
        o.external ? std::vector<RunKind>{RunKind::Distributed} : o.runs;
    for (RunKind kind : kinds) {
      EngineRunOptions e;
      e.kind = kind;
      e.distributed = o.distributed;
      e.external = o.external;
      e.external_name = o.external_name;
      e.dir = (work / ("run-" + (o.external ? o.external_name : run_name(kind)))).string();
      e.progress = o.progress;
      std::optional<EngineRun> run = run_engine_experiment(workload, e, error);
      if (!run) return std::nullopt;
      report += format_table2(*run, table2(*run)) + "\n";
      runs.push_back(std::move(*run));
    }
    if (runs.empty()) {
      error = "no allocator to run";
      return std::nullopt;
    }
    for (const BatchRecord& b : runs.front().batches) problems.push_back(b.problem);
    source = "vehicles where the " + runs.front().allocator +
             " engine run had them at each batch start, all the batch's points known";
  } else {
    problems = pooled_problems(o);
    source = fmt::format("{} seed(s) from {}, no engine: vehicles where the greedy left them",
                         std::max(1, o.seeds), o.workload.seed);
  }
  say(fmt::format("allocation quality: {} batches (exact solvers)...", problems.size()));
  QualityOptions quality;
  quality.headings = o.headings;
  quality.protocol = o.distributed.protocol;
  quality.network = o.distributed.network;
  const std::vector<QualityRow> rows = run_quality(problems, quality);
  report += format_quality(summarise_quality(rows, quality), o.headings, source);
  if (!write_text(out / "report.txt", report, result, error) ||
      !write_text(out / "quality.csv", quality_csv(rows), result, error) ||
      !write_text(out / "points.csv", points_csv(problems, workload.frame()), result, error) ||
      !write_text(out / "starts.csv", starts_csv(problems, workload.frame()), result, error)) {
    return std::nullopt;
  }
  if (!runs.empty()) {
    std::vector<BreakdownBar> bars = {BreakdownBar{"paper (HIL, internet)", 3.59, 3.01, 384.74}};
    for (const EngineRun& run : runs) {
      const Table2 t = table2(run);
      bars.push_back(BreakdownBar{"this run, " + run.allocator, t.rows[0].seconds.mean,
                                  t.rows[1].seconds.mean, t.rows[2].seconds.mean});
    }
    const BatchRecord* example = example_batch(runs.front(), o.example_batch);
    if (!example) {
      error = fmt::format("--example-batch {}: no such batch", o.example_batch.value_or(0));
      return std::nullopt;
    }
    if (!write_text(out / "missions.csv", missions_csv(runs), result, error) ||
        !write_text(out / "batches.csv", batches_csv(runs), result, error) ||
        !write_text(out / "figure13-trajectories.svg",
                    trajectories_svg(figure13(runs.front(), *example, o.workload.side)), result,
                    error) ||
        !write_text(out / "figure14-breakdown.svg",
                    breakdown_svg("Distribution of total execution time per mission", bars),
                    result, error)) {
      return std::nullopt;
    }
  }
  result.report = std::move(report);
  return result;
}

}  // namespace csl::experiment
