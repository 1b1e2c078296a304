#pragma once
// The engine's CCS port over DDS (runtime/engine/ccs_port.h; docs/DDS.md): no fleet in
// the engine's process. Each cycle:
//   publish(changed)  merges the changes into the whole Task_State and writes it on
//                     rt/csl/task_state (RELIABLE, TRANSIENT_LOCAL: a vehicle that starts
//                     late reads the latest at once); it is written again every
//                     resend_seconds of wall time, so that a vehicle that lost one hears it.
//   collect()         reads each vehicle's latest task report (rt/csl/ccs/task_report)
//                     and whether it is alive (its liveliness, MANUAL_BY_TOPIC, lease
//                     lease_seconds), and turns them into task updates: done when a vehicle
//                     did it; assigned to the live vehicle whose agreed plan holds it (the
//                     one flying it first); back to todo when the vehicle it was assigned
//                     to is no longer alive (the paper's timeout; journaled like every
//                     update) or no longer plans it. A hand-over goes assigned -> todo ->
//                     assigned (docs/SEMANTICS.md section 3). The vehicles' Resource_State
//                     (rt/csl/resource_state) is reported once per resource_period.
// The port also owns the engine's reader of external signals (rt/csl/signal,
// signal_reader.h), in its participant: signals() is one more signal source of the run.
#include <chrono>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dds/codec.h"
#include "dds/endpoint.h"
#include "dds/entity.h"
#include "dds/signal_reader.h"
#include "runtime/engine/ccs_port.h"
#include "sim/ccs/task_updates.h"

namespace csl::dds {

struct EnginePortOptions {
  int domain = 0;
  std::string config_xml;  // dds/config.h
  double lease_seconds = 1.5;     // wall seconds; as the vehicles' (kDefaultLeaseSeconds)
  double resend_seconds = 1.0;    // wall seconds between writes of an unchanged Task_State
  double resource_period = 1.0;   // engine seconds between Resource_State reports
  std::ostream* log = nullptr;    // one line per vehicle seen, lost, back, and per task
                                  // left todo (below)
  // Wall seconds a task may stay todo while a vehicle is alive before the log says so,
  // with each live vehicle's epoch (vehicles whose epochs differ have not agreed on a
  // plan; docs/DDS.md, "The engine's port"); and again when it is assigned. 0: never.
  double todo_warning_seconds = 10;
};

// A vehicle whose liveliness was lost, for measurements.
struct VehicleLoss {
  std::string vehicle;
  double engine_time = 0;
  std::chrono::steady_clock::time_point noticed;
};

class EnginePort final : public runtime::CcsPort {
 public:
  static std::unique_ptr<EnginePort> open(EnginePortOptions options, std::string& error);

  void publish(const ir::TaskState& changed) override;
  runtime::CcsReport collect() override;

  // Vehicles alive now (their liveliness holds).
  [[nodiscard]] std::vector<std::string> live_vehicles() const;
  [[nodiscard]] const std::vector<VehicleLoss>& losses() const { return losses_; }
  // The signals read on rt/csl/signal; it lives as long as the port.
  [[nodiscard]] SignalReader& signals() { return *signals_; }

 private:
  EnginePort(EnginePortOptions options, Participant participant, Writer<TaskStateMsg> tasks,
             Reader<TaskReportMsg> reports, Reader<ResourceStateMsg> resources,
             std::unique_ptr<SignalReader> signals);
  void write_tasks();
  void read_reports();
  void decide(double now);
  void warn_todo();  // options_.todo_warning_seconds
  [[nodiscard]] bool may_be_alive(const std::string& vehicle) const;

  EnginePortOptions options_;
  Participant participant_;
  Writer<TaskStateMsg> task_writer_;
  Reader<TaskReportMsg> report_reader_;
  Reader<ResourceStateMsg> resource_reader_;
  std::unique_ptr<SignalReader> signals_;  // deleted before the participant
  std::chrono::steady_clock::time_point opened_, last_write_;
  std::map<std::string, ir::TaskRecord> tasks_;  // the whole Task_State, by id
  struct Todo {  // a task todo while a vehicle is alive: since when, and whether logged
    std::chrono::steady_clock::time_point since;
    bool logged = false;
  };
  std::map<std::string, Todo> todo_;
  double now_ = 0;
  bool written_ = false;
  struct Vehicle {
    TaskReport report;
    bool alive = false;
  };
  std::map<std::string, Vehicle> vehicles_;
  std::map<std::string, ir::ResourceRecord> resources_;
  double next_resources_ = 0;
  bool resources_changed_ = false;
  ccs::TaskUpdates updates_;
  ccs::ForwardedUpdates forwarded_;
  std::vector<VehicleLoss> losses_;
};

}  // namespace csl::dds
