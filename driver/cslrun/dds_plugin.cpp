#include "driver/cslrun/dds_plugin.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "dds/config.h"
#include "dds/engine_port.h"
#include "dds/topics.h"
#include "driver/command_line.h"
#include "runtime/engine/atomic_file.h"
#include "runtime/engine/engine.h"
#include "sim/runner/stop_predicate.h"
#include "sim/runner/summary.h"

namespace csl::driver {

struct DdsPlugin::Options {
  bool dds = false;
  int domain = 0;
  std::optional<std::string> config;
  double lease = dds::kDefaultLeaseSeconds;
  double todo_warning = dds::EnginePortOptions{}.todo_warning_seconds;
};

DdsPlugin::DdsPlugin() : o_(std::make_unique<Options>()) {}
DdsPlugin::~DdsPlugin() = default;

bool DdsPlugin::selected() const { return o_->dds; }

void DdsPlugin::add_options(CLI::App& app) {
  auto* g = app.add_option_group("DDS", "One process per vehicle over DDS (--dds; docs/DDS.md)");
  g->add_flag("--dds", o_->dds,
              "Run against vehicle processes (cslvehicle, cslfleet up) over DDS");
  g->add_option("--domain", o_->domain, "DDS domain id (as the vehicles')")
      ->check(CLI::Range(0, dds::kMaxDomainId))
      ->default_val(0);
  g->add_option("--dds-config", o_->config,
                "CycloneDDS XML configuration (default: CYCLONEDDS_URI if set, else the "
                "one-machine configuration dds/cyclonedds-localhost.xml)")
      ->check(CLI::ExistingFile);
  g->add_option("--lease", o_->lease,
                "Wall seconds without a vehicle's heartbeat after which it is lost and its "
                "tasks go back to todo")
      ->check(number_in(0.05, 3600))
      ->default_val(dds::kDefaultLeaseSeconds);
  g->add_option("--todo-warning", o_->todo_warning,
                "Wall seconds a task may stay todo while a vehicle is alive before a line "
                "says so, with the vehicles' epochs (0: never)")
      ->check(number_in(0, 86400))
      ->default_val(o_->todo_warning);
}

std::unique_ptr<runtime::CcsPort> DdsPlugin::make(const CcsContext& context, std::string& error) {
  auto config = dds::choose_config(o_->config, error);
  if (!config) {
    error = "cslrun: " + error;
    return nullptr;
  }
  dds::EnginePortOptions options;
  options.domain = o_->domain;
  options.config_xml = std::move(*config);
  options.lease_seconds = o_->lease;
  options.todo_warning_seconds = o_->todo_warning;
  options.log = &std::cerr;
  auto port = dds::EnginePort::open(std::move(options), error);
  if (!port) {
    error = "cslrun: " + error;
    return nullptr;
  }
  port_ = port.get();
  out_dir_ = context.out_dir;
  rpl_dir_ = context.rpl_dir;
  period_ = context.period;
  return port;
}

void DdsPlugin::configure(runtime::EngineConfig& config) const {
  if (port_ != nullptr) config.signal_sources.push_back(&port_->signals());
}

bool DdsPlugin::done(const runtime::Engine& engine) {
  if (port_ == nullptr || engine.timed_patches().pending()) return false;
  std::error_code ec;
  if (std::filesystem::exists(
          std::filesystem::path(rpl_dir_) / fmt::format("{}.xml", engine.next_rpl()), ec)) {
    return false;
  }
  const double now = runtime::cycle_time(engine.next_cycle() - 1, period_);
  // Vehicles may join at any time (by hand, from another computer): an open travel task
  // keeps the run going even while no vehicle is alive.
  return sim_runner::quiescent(engine.state(), now, {true});
}

bool DdsPlugin::after_run(runtime::Engine& engine, std::ostream& out, std::string& error) {
  if (port_ == nullptr) return true;
  auto history = sim_runner::read_task_history(engine.journal().database(), error);
  if (!history) return false;
  std::string text = "tasks\n";
  text += fmt::format("{:<8} {:<16} {:>8} {:>9} {:<14} {:>8} {:<9} {}\n", "task", "mission",
                      "created", "assigned", "agent", "ended", "status", "assignments");
  for (const sim_runner::TaskSummary& t : sim_runner::summarise_tasks(*history)) {
    text += fmt::format("{:<8} {:<16} {:>8.2f} {:>9} {:<14} {:>8} {:<9} {}\n", t.task, t.mission,
                        t.created, t.assigned ? fmt::format("{:.2f}", *t.assigned) : "-",
                        t.agent.empty() ? "-" : t.agent,
                        t.ended ? fmt::format("{:.2f}", *t.ended) : "-",
                        ir::to_string(t.status), t.assignments);
  }
  text += fmt::format("vehicles alive at the end: {}\n", port_->live_vehicles().size());
  runtime::WriteResult written = runtime::write_file_atomic(
      (std::filesystem::path(out_dir_) / "summary.txt").string(), text, runtime::SyncMode::None);
  if (!written.ok) {
    error = written.error;
    return false;
  }
  out << text;
  return true;
}

std::unique_ptr<CcsPlugin> make_dds_plugin() { return std::make_unique<DdsPlugin>(); }

}  // namespace csl::driver
