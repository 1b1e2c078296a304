#pragma once
// One vehicle as its own process (cslvehicle; docs/DDS.md): the simulated airframe and
// its primitives (sim/fleet), its agent of the distributed CCS protocol
// (sim/ccs/protocol_agent.h, used through its interface), talking only over DDS. Each
// round, every `round_seconds` of simulated time (wall time / speed):
//   - reads the latest Task_State (rt/csl/task_state) and the other vehicles' protocol
//     messages (rt/csl/ccs/agent_message), each sample dropped with probability `drop`
//     (a test knob for message loss);
//   - flies from its time to now;
//   - gives its agent the open tasks (the Task_State's open tasks less those done or
//     being flown by any vehicle it hears), its pose and the task it flies (or that it
//     gave up the one it flew: ProtocolAgent::give_up_started), the messages, and runs
//     one protocol round; broadcasts its message;
//   - flies the task it started, then its own agreed claims in order;
//   - reports to the engine (rt/csl/ccs/task_report; its liveliness is the heartbeat)
//     and, once per simulated second or on a change of task, its RESOURCE.
// A peer not heard for the lease has left, as the engine decides for vehicles. Another
// process with this vehicle's id (dds/duplicate_watch.h): if it started earlier and is
// heard for the confirm time, this one stops (writes nothing more); if later, this one
// goes on and re-writes its report and RESOURCE every round while it hears it.
#include <atomic>
#include <chrono>
#include <iosfwd>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "dds/codec.h"
#include "dds/duplicate_watch.h"
#include "dds/endpoint.h"
#include "dds/entity.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/protocol_agent.h"
#include "sim/fleet/fleet.h"
#include "sim/runner/sim_inputs.h"

namespace csl::dds {

struct VehicleNodeOptions {
  sim_runner::VehicleSpec vehicle;
  int domain = 0;
  std::string config_xml;
  double speed = 1;            // simulated seconds per wall second
  double drop = 0;             // probability that a received sample is dropped
  // Test knob: every protocol message from these vehicles is dropped (a one-way link:
  // they still hear this one; docs/CCS.md, "Network and membership").
  std::set<std::string> deaf_to;
  double lease_seconds = 1.5;  // wall seconds
  double round_seconds = 0.25; // simulated seconds per protocol round
  std::uint64_t seed = 1;      // of the drops
  // The distributed protocol (docs/CCS.md): plan consensus (Improved, the default, as
  // in-process) or the paper's greedy consensus (docs/DDS.md, "Allocators").
  ccs::AllocatorKind allocator = ccs::AllocatorKind::Improved;
  // Wall seconds over which another process with this id that started earlier must be
  // heard before this one stops (docs/DDS.md, "One process per vehicle id").
  double duplicate_confirm_seconds = kDefaultDuplicateConfirmSeconds;
  std::ostream* log = nullptr; // a line per task started and done
};

// The shortest wall interval between rounds, whatever --speed: 100 rounds per second.
inline constexpr double kMinRoundWallSeconds = 0.01;

class VehicleNode {
 public:
  static std::unique_ptr<VehicleNode> open(VehicleNodeOptions options, std::string& error);
  ~VehicleNode();

  // Runs rounds until `stop` becomes true or this process has yielded its id.
  void run(const std::atomic<bool>& stop);
  // One round now (none once it has yielded its id).
  void round();

  [[nodiscard]] const std::string& id() const { return options_.vehicle.id; }
  [[nodiscard]] const Incarnation& incarnation() const { return duplicates_.self(); }
  // Set once another process with this id, started earlier, has been heard for the
  // confirm time: this one has stopped and writes nothing more. That process.
  [[nodiscard]] const std::optional<Incarnation>& yielded_to() const { return yielded_to_; }

 private:
  struct Endpoints;
  VehicleNode(VehicleNodeOptions options, std::unique_ptr<Endpoints> endpoints);
  [[nodiscard]] double now() const;
  [[nodiscard]] double wall_seconds() const;  // since the start, for the duplicate watch
  // Simulated seconds without a peer's message after which the agent drops it: the lease.
  [[nodiscard]] double agent_timeout() const;
  [[nodiscard]] bool dropped();
  void read_tasks();
  void fly(double now);
  std::vector<AgentWire> read_messages(double now);
  void bid(double now, const std::vector<AgentWire>& messages);
  void assign_plan(double now);
  void report(double now);
  // The log's line when a peer is first heard, heard again after the lease, or not heard
  // for the lease (so a log shows which vehicles heard which).
  void log_peers(double now);
  // The log's line the first time a Task_State comes from a writer (at most
  // kMostLoggedTaskWriters), and when the open view changes (at most one line every
  // kOpenViewLogSeconds of wall time, so a view that changes every round cannot flood the
  // log; the latest view is always written within that time): what a hang whose epochs are
  // replaced without end needs to show whether the vehicles' views differ, and why
  // (docs/DDS.md, "Allocators").
  void log_task_state_writer(dds_instance_handle_t writer, std::size_t tasks);
  void log_open_view();
  [[nodiscard]] std::vector<std::string> open_view(double now) const;
  [[nodiscard]] bool engine_open(const std::string& task) const;
  struct Peer;
  [[nodiscard]] bool heard_lately(const Peer& peer, double now) const;
  // The task it flies and keeps (not done, open in the Task_State, not one to give up).
  [[nodiscard]] std::optional<std::string> own_flight(double now) const;

  VehicleNodeOptions options_;
  std::unique_ptr<Endpoints> endpoints_;
  std::chrono::steady_clock::time_point start_;
  DuplicateWatch duplicates_;
  std::optional<Incarnation> yielded_to_;
  std::mt19937_64 rng_;
  sim::Fleet fleet_;  // this one vehicle, in a frame at its start
  ccs::DubinsCostModel model_;
  ccs::TaskBook book_;  // definitions are added or replaced, never removed (the agent's)
  std::map<std::string, ir::TaskRecord> tasks_;  // the latest Task_State
  std::set<std::string> done_;  // done here, not yet done in the Task_State
  // What the latest message heard from a peer said, or, when newer, what a vehicle that
  // hears it relayed of it (a one-way link: docs/CCS.md, "Network and membership").
  struct Peer {
    double heard = -std::numeric_limits<double>::infinity();    // its own last message
    double relayed = -std::numeric_limits<double>::infinity();  // a relay, if newer
    std::string flying;
    std::vector<std::string> done;
    bool hearing = false;  // what the log last said: "hears" (true) or "no longer hears"
  };
  void read_relays(const AgentWire& wire, double now);
  [[nodiscard]] bool known_lately(const Peer& peer, double now) const;  // directly or relayed
  std::map<std::string, Peer> peers_;
  std::unique_ptr<ccs::ProtocolAgent> agent_;
  struct Started {
    std::string task;
    double start = 0, seconds = 0;
    sim::Pose end;
    bool closed = false;
  };
  std::optional<Started> started_;
  std::vector<std::string> open_;  // the agent's open tasks this round
  static constexpr std::size_t kMostLoggedTaskWriters = 8;
  static constexpr double kOpenViewLogSeconds = 1;
  std::set<dds_instance_handle_t> task_writers_;  // the Task_State's writers logged
  std::vector<std::string> logged_open_;          // the open view the log last showed
  double open_view_logged_at_ = -std::numeric_limits<double>::infinity();  // wall seconds
  int open_view_changes_ = 0;                     // since that line
  std::vector<PlanStep> settled_plan_;
  TaskReport last_report_;
  std::chrono::steady_clock::time_point last_report_write_;
  double next_resource_ = 0;
  bool task_changed_ = true;
};

}  // namespace csl::dds
