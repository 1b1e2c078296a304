#include "experiment/engine_run.h"

#include <chrono>
#include <filesystem>
#include <map>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "analysis/prepatch_reviewer.h"
#include "runtime/engine/rpl_folder.h"
#include "runtime/engine/engine.h"
#include "sim/geometry/pose.h"
#include "sim/runner/allocator.h"
#include "sim/runner/fleet_port.h"
#include "sim/runner/summary.h"

namespace csl::experiment {
namespace {

namespace fs = std::filesystem;
using WallClock = std::chrono::steady_clock;

double seconds_since(WallClock::time_point t) {
  return std::chrono::duration<double>(WallClock::now() - t).count();
}

std::vector<sim_runner::VehicleSpec> vehicle_specs(const Workload& w) {
  const sim::LocalFrame frame = w.frame();
  std::vector<sim_runner::VehicleSpec> specs;
  for (const StartVehicle& v : w.vehicles) {
    sim_runner::VehicleSpec s;
    s.id = v.id;
    s.params.speed = w.options.speed;
    s.params.turn_radius = w.options.turn_radius;
    s.position = frame.to_geo(v.pose.position, s.params.altitude);
    s.yaw_degrees = sim::yaw_degrees_from_heading(v.pose.heading);
    specs.push_back(s);
  }
  return specs;
}

// An external fleet's vehicles where the engine's Resource_State has them (their start
// where it has none yet).
std::vector<ccs::Agent> agents_reported(const runtime::Engine& engine, const Workload& w) {
  const sim::LocalFrame frame = w.frame();
  std::vector<ccs::Agent> agents;
  for (const StartVehicle& v : w.vehicles) {
    ccs::Agent a{v.id, v.pose, w.options.speed, w.options.turn_radius};
    for (const ir::ResourceRecord& r : engine.state().resources().resources) {
      if (r.agent_id != v.id) continue;
      a.pose = sim::Pose{frame.to_local(r.lat, r.lon),
                         sim::heading_from_yaw_degrees(r.yaw.value_or(0))};
    }
    agents.push_back(std::move(a));
  }
  return agents;
}

std::vector<ccs::Agent> agents_now(const sim::Fleet& fleet) {
  std::vector<ccs::Agent> agents;
  for (const sim::Vehicle& v : fleet.vehicles()) {
    agents.push_back(ccs::Agent{v.id(), v.pose(), v.params().speed, v.params().turn_radius});
  }
  return agents;
}

ccs::Problem problem_of(std::vector<ccs::Agent> agents, const Batch& batch) {
  std::vector<ccs::Task> tasks;
  for (const Arrival& a : batch.arrivals) {
    sim::TaskGeometry g;
    g.kind = ir::PrimitiveKind::VisitPoint;
    g.points = {a.point};
    tasks.push_back(ccs::Task{a.task, g});
  }
  return ccs::make_problem(std::move(agents), std::move(tasks));
}

// What a batch that did not finish left: each of its submitted missions' tasks that is
// not done, with its status and agent (e.g. "b01-03 assigned to uav2, b01-04 todo"), and
// the missions not submitted yet.
std::string unfinished_tasks(const runtime::Engine& engine, const Batch& batch,
                             std::size_t submitted) {
  std::string text;
  const auto add = [&text](const std::string& part) {
    text += (text.empty() ? "" : ", ") + part;
  };
  for (std::size_t i = 0; i < submitted; ++i) {
    const std::string& task = batch.arrivals[i].task;
    const runtime::TaskId id = engine.state().find_task(task);
    if (!id.valid()) {
      add(task + " not created");
      continue;
    }
    const runtime::TaskEntry& t = engine.state().task(id);
    if (t.status == ir::TaskStatus::Done) continue;
    add(task + " " + std::string(ir::to_string(t.status)) +
        (t.agent.empty() ? "" : " to " + t.agent));
  }
  if (submitted < batch.arrivals.size())
    add(std::to_string(batch.arrivals.size() - submitted) + " missions not submitted");
  return text.empty() ? "every task done, a patch not applied" : text;
}

// The three times of every mission from the journal's task history.
bool read_times(runtime::Engine& engine, std::vector<MissionRecord>& missions,
                std::string& error) {
  const auto history = sim_runner::read_task_history(engine.journal().database(), error);
  if (!history) return false;
  std::map<std::string, MissionRecord*> by_task;
  for (MissionRecord& m : missions) by_task[m.task] = &m;
  std::map<std::string, bool> seen_assigned;
  for (const sim_runner::HistoryEvent& e : *history) {
    auto it = by_task.find(e.task);
    if (it == by_task.end()) continue;
    MissionRecord& m = *it->second;
    if (!e.from) m.published = e.time;
    if (e.to == ir::TaskStatus::Assigned) {
      if (!seen_assigned[e.task]) m.assigned = e.time;
      seen_assigned[e.task] = true;
      ++m.assignments;
    }
    if (e.to == ir::TaskStatus::Done) {
      m.done = e.time;
      m.agent = e.agent;
    }
  }
  for (const MissionRecord& m : missions) {
    if (!seen_assigned[m.task] || m.done <= 0) {
      error = "task " + m.task + ": no assignment or completion in the journal";
      return false;
    }
  }
  return true;
}

std::unique_ptr<sim_runner::Allocator> make_allocator(const EngineRunOptions& options,
                                                      const sim::LocalFrame& frame) {
  switch (options.kind) {
    case RunKind::Distributed:
      return sim_runner::make_distributed_allocator(options.distributed);
    case RunKind::Greedy:
      return sim_runner::make_centralised_allocator(frame);
    case RunKind::Improved: {
      ccs::CcsOptions improved;
      improved.allocator = ccs::AllocatorKind::Improved;
      // Its challenger is computed only when the tasks or agents change, not on every
      // cycle's motion noise, so a smaller margin than the default 5 % is safe.
      improved.hysteresis.relative = kImprovedHysteresis;
      return sim_runner::make_centralised_allocator(frame, improved);
    }
  }
  return sim_runner::make_centralised_allocator(frame);
}

}  // namespace

std::string run_name(RunKind kind) {
  switch (kind) {
    case RunKind::Distributed:
      return "distributed";
    case RunKind::Greedy:
      return "greedy";
    case RunKind::Improved:
      return "improved";
  }
  return "greedy";
}

std::optional<EngineRun> run_engine_experiment(const Workload& workload,
                                               const EngineRunOptions& options,
                                               std::string& error) {
  const WallClock::time_point started = WallClock::now();
  const fs::path dir(options.dir);
  const fs::path rpl = dir / "rpl";
  const fs::path engine_dir = dir / "engine";
  std::error_code ec;
  fs::remove_all(rpl, ec);
  fs::remove_all(engine_dir, ec);
  fs::create_directories(rpl, ec);
  fs::create_directories(engine_dir, ec);
  if (ec) {
    error = dir.string() + ": cannot create: " + ec.message();
    return std::nullopt;
  }
  const sim::LocalFrame frame = workload.frame();
  std::unique_ptr<sim_runner::FleetPort> fleet_port;
  std::unique_ptr<ExternalFleet> external;
  if (options.external) {
    external = options.external(vehicle_specs(workload), dir.string(), error);
    if (!external) return std::nullopt;
  } else {
    sim_runner::FleetPortOptions port_options;
    port_options.vehicles = vehicle_specs(workload);
    // The Resource_State goes out whenever a vehicle's task changes; the periodic report
    // only feeds resources.xml, which nothing here reads.
    port_options.resource_period = 1e9;
    fleet_port = std::make_unique<sim_runner::FleetPort>(frame, make_allocator(options, frame),
                                                         port_options);
  }
  runtime::CcsPort& port = external ? external->port() : *fleet_port;
  // The external fleet's clock: cycle k at k x period / speed wall seconds from here.
  const WallClock::time_point paced_from = WallClock::now();
  std::map<std::string, VehicleTrack> reported_tracks;  // an external fleet's, one a second
  double next_track_sample = 0;
  runtime::PosixFileWriter writer(runtime::SyncMode::None);
  runtime::EngineConfig config;
  config.rpl_dir = rpl.string();
  config.out_dir = engine_dir.string();
  config.period = options.period;
  config.sync = false;
  analysis::PrePatchReviewer reviewer({options.period, false});  // as cslrun does
  config.reviewer = &reviewer;
  auto opened = runtime::Engine::open(config, port, writer);
  if (!opened.engine) {
    error = opened.error;
    return std::nullopt;
  }
  runtime::Engine& engine = *opened.engine;

  EngineRun run;
  run.allocator = external ? options.external_name : run_name(options.kind);
  const runtime::RplFolder folder(rpl.string());
  int submitted = 0;
  double idle_seconds = 0;
  std::int64_t idle_cycles = 0;
  for (const Batch& batch : workload.batches) {
    BatchRecord record;
    record.batch = batch.index;
    record.start = static_cast<double>(engine.next_cycle()) * options.period;
    record.problem = BatchProblem{
        batch.index,
        problem_of(external ? agents_reported(engine, workload) : agents_now(fleet_port->fleet()),
                   batch),
        workload.options.seed};
    std::size_t next = 0;
    const std::int64_t done_before = engine.status().count(ir::TaskStatus::Done);
    const auto batch_size = static_cast<std::int64_t>(batch.arrivals.size());
    for (;;) {
      const double now = static_cast<double>(engine.next_cycle()) * options.period;
      if (now - record.start > options.max_batch_seconds) {
        error = fmt::format("batch {} not done after {:g} s ({})", batch.index + 1,
                            options.max_batch_seconds, unfinished_tasks(engine, batch, next));
        return std::nullopt;
      }
      while (next < batch.arrivals.size() && record.start + batch.arrivals[next].offset <= now) {
        const Arrival& a = batch.arrivals[next++];
        MissionRecord m;
        m.batch = batch.index;
        m.task = a.task;
        m.mission = a.mission;
        m.submitted = record.start + a.offset;
        auto number = folder.submit(mission_patch(a, frame), runtime::SyncMode::None, error);
        if (!number) return std::nullopt;
        m.patch = static_cast<int>(*number);
        ++submitted;
        run.missions.push_back(m);
      }
      if (external) {
        std::this_thread::sleep_until(
            paced_from + std::chrono::duration_cast<WallClock::duration>(
                             std::chrono::duration<double>(now / external->speed())));
      }
      const std::int64_t applied_before = engine.status().applied;
      const WallClock::time_point cycle_start = WallClock::now();
      if (!engine.run_cycle(error)) return std::nullopt;
      const double cycle_seconds = seconds_since(cycle_start);
      const std::string port_error = external ? external->error() : fleet_port->error();
      if (!port_error.empty()) {
        error = port_error;
        return std::nullopt;
      }
      if (external && now >= next_track_sample) {
        for (const ir::ResourceRecord& r : engine.state().resources().resources) {
          VehicleTrack& t = reported_tracks[r.agent_id];
          t.vehicle = r.agent_id;
          t.samples.push_back(TrackSample{now, frame.to_local(r.lat, r.lon)});
        }
        next_track_sample = now + 1.0;
      }
      const runtime::EngineStatus status = engine.status();
      if (status.rejected > 0) {
        error = "a mission patch was rejected (see " + rpl.string() + ")";
        return std::nullopt;
      }
      if (status.applied > applied_before) {
        run.missions[static_cast<std::size_t>(status.applied - 1)].patch_cycle_ms =
            cycle_seconds * 1e3;
      } else {
        idle_seconds += cycle_seconds;
        ++idle_cycles;
      }
      const bool minute_over = now >= record.start + workload.options.batch_seconds;
      if (minute_over && next == batch.arrivals.size() && status.applied == submitted &&
          status.count(ir::TaskStatus::Done) - done_before == batch_size) {
        record.end = now;
        break;
      }
    }
    run.batches.push_back(std::move(record));
    if (options.progress) {
      const BatchRecord& b = run.batches.back();
      options.progress(run.allocator + ": batch " + std::to_string(b.batch + 1) + "/" +
                       std::to_string(workload.batches.size()) + ", " +
                       std::to_string(batch.arrivals.size()) + " missions, t=" +
                       std::to_string(static_cast<long long>(b.end)) + " s");
    }
  }
  if (!engine.finish(error)) return std::nullopt;
  if (!read_times(engine, run.missions, error)) return std::nullopt;
  if (external) {
    for (auto& [id, t] : reported_tracks) run.tracks.push_back(std::move(t));
  } else {
    for (const sim::Vehicle& v : fleet_port->fleet().vehicles()) {
      VehicleTrack t{v.id(), {}};
      for (const sim::TrackPoint& p : v.track()) t.samples.push_back(TrackSample{p.time, p.position});
      run.tracks.push_back(std::move(t));
    }
  }
  run.cycles = engine.next_cycle();
  run.simulated_seconds = static_cast<double>(engine.next_cycle()) * options.period;
  run.wall_seconds = seconds_since(started);
  run.idle_cycle_us = idle_cycles > 0 ? idle_seconds / static_cast<double>(idle_cycles) * 1e6 : 0;
  return run;
}

}  // namespace csl::experiment
