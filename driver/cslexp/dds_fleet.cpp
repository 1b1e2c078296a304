#include "driver/cslexp/dds_fleet.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "dds/config.h"
#include "dds/engine_port.h"
#include "dds/epoch_watch.h"
#include "driver/child_process.h"
#include "frontend/xml/state_xml.h"

namespace csl::driver {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool write_fleet_file(const std::vector<sim_runner::VehicleSpec>& vehicles, const fs::path& path,
                      std::string& error) {
  ir::ResourceState state{"fleet", 0, {}};
  for (const sim_runner::VehicleSpec& v : vehicles) {
    ir::ResourceRecord r;
    r.agent_id = v.id;
    r.lat = v.position.lat;
    r.lon = v.position.lon;
    r.alt = v.position.alt;
    r.yaw = v.yaw_degrees;
    r.velocity = v.params.speed;
    state.resources.push_back(std::move(r));
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << frontend::write_resource_state(state);
  if (!out.flush()) {
    error = path.string() + ": cannot write";
    return false;
  }
  return true;
}

class DdsFleet final : public experiment::ExternalFleet {
 public:
  DdsFleet(pid_t fleet, std::string log, double speed)
      : fleet_(fleet), log_(std::move(log)), speed_(speed) {}
  DdsFleet(const DdsFleet&) = delete;
  DdsFleet& operator=(const DdsFleet&) = delete;
  ~DdsFleet() override {
    port_.reset();
    if (ended_) return;
    ::kill(fleet_, SIGTERM);
    const auto deadline = Clock::now() + std::chrono::duration<double>(kStopSeconds);
    while (Clock::now() < deadline) {
      if (::waitpid(fleet_, nullptr, WNOHANG) == fleet_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(fleet_, SIGKILL);  // its vehicles end with it (cslvehicle --exit-with-parent)
    ::waitpid(fleet_, nullptr, 0);
  }

  // The port's log (vehicles joined and lost, tasks left todo) goes to `log_path`.
  bool open(dds::EnginePortOptions options, const fs::path& log_path, std::string& error) {
    port_log_.open(log_path, std::ios::binary | std::ios::trunc);
    if (!port_log_) {
      error = log_path.string() + ": cannot write";
      return false;
    }
    options.log = &port_log_;
    port_ = dds::EnginePort::open(std::move(options), error);
    if (port_ == nullptr) return false;
    // No configuration: the domain exists in this process already (the port's), and
    // CycloneDDS refuses to configure it again.
    watch_ = dds::EpochWatch::open(options.domain, "", error);
    return watch_ != nullptr;
  }

  // Waits until every vehicle's heartbeat has arrived and the vehicles have heard each
  // other (else the first to hear a task would plan it alone: docs/DDS.md, "Start-up").
  bool join(std::vector<std::string> ids, double seconds, std::string& error) {
    std::sort(ids.begin(), ids.end());
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      (void)port_->collect();  // reads the heartbeats (no task is published yet)
      std::vector<std::string> live = port_->live_vehicles();
      std::sort(live.begin(), live.end());
      const bool together = watch_->share_an_epoch(ids);
      if (std::includes(live.begin(), live.end(), ids.begin(), ids.end()) && together) {
        watch_.reset();
        return true;
      }
      if (error = this->error(); !error.empty()) return false;
      if (Clock::now() >= deadline) {
        error = fmt::format("{} of {} vehicles joined{} within {:g} s (see {})", live.size(),
                            ids.size(), together ? "" : ", not all in one epoch", seconds, log_);
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  runtime::CcsPort& port() override { return *port_; }
  [[nodiscard]] double speed() const override { return speed_; }
  std::string error() override {
    int status = 0;
    if (!ended_ && ::waitpid(fleet_, &status, WNOHANG) == fleet_) {
      ended_ = true;
      ended_how_ = describe_exit(status);
    }
    if (ended_) return fmt::format("cslfleet {} (see {})", ended_how_, log_);
    if (port_ && !port_->losses().empty()) {
      return fmt::format("vehicle {} lost (no heartbeat within the lease; see {})",
                         port_->losses().front().vehicle, log_);
    }
    return {};
  }

 private:
  pid_t fleet_;
  std::string log_;
  double speed_;
  bool ended_ = false;
  std::string ended_how_;
  std::ofstream port_log_;  // outlives port_
  std::unique_ptr<dds::EnginePort> port_;
  std::unique_ptr<dds::EpochWatch> watch_;  // until the fleet has joined
};

}  // namespace

experiment::ExternalFleetFactory dds_fleet(DdsFleetOptions o) {
  return [o](const std::vector<sim_runner::VehicleSpec>& vehicles, const std::string& dir,
             std::string& error) -> std::unique_ptr<experiment::ExternalFleet> {
    if (vehicles.empty()) {
      error = "no vehicle to start";
      return nullptr;
    }
    const auto xml = dds::choose_config(o.config, error);
    if (!xml) return nullptr;
    const fs::path fleet_file = fs::path(dir) / "fleet.xml";
    const std::string log = (fs::path(dir) / "fleet.log").string();
    if (!write_fleet_file(vehicles, fleet_file, error)) return nullptr;
    std::vector<std::string> args = {o.cslfleet,
                                     "up",
                                     "--fleet",
                                     fleet_file.string(),
                                     "--domain",
                                     std::to_string(o.domain),
                                     "--speed",
                                     fmt::format("{:.12g}", o.speed),
                                     "--drop",
                                     fmt::format("{:.12g}", o.drop),
                                     "--lease",
                                     fmt::format("{:.12g}", o.lease_seconds),
                                     "--turn-radius",
                                     fmt::format("{:.12g}", vehicles.front().params.turn_radius),
                                     "--exit-with-parent"};
    if (o.config) {
      args.push_back("--dds-config");
      args.push_back(*o.config);
    }
    const pid_t pid = spawn_program(args, log, error);
    if (pid < 0) return nullptr;
    auto fleet = std::make_unique<DdsFleet>(pid, log, o.speed);
    dds::EnginePortOptions port;
    port.domain = o.domain;
    port.config_xml = *xml;
    port.lease_seconds = o.lease_seconds;
    if (!fleet->open(std::move(port), fs::path(dir) / "port.log", error)) return nullptr;
    std::vector<std::string> ids;
    for (const sim_runner::VehicleSpec& v : vehicles) ids.push_back(v.id);
    if (!fleet->join(std::move(ids), o.join_seconds, error)) return nullptr;
    return fleet;
  };
}

}  // namespace csl::driver
