#include "dds/vehicle_node.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <ostream>
#include <thread>

#include "dds/topics.h"
#include "ir/vocabulary.h"
#include "sim/ccs/problem.h"
#include "sim/geometry/pose.h"
#include "sim/geometry/primitive_geometry.h"

namespace csl::dds {

struct VehicleNode::Endpoints {
  Participant participant;
  Reader<TaskStateMsg> tasks;
  Reader<AgentMessageMsg> messages_in;
  Writer<AgentMessageMsg> messages_out;
  Writer<TaskReportMsg> reports;
  Writer<ResourceStateMsg> resources;
};

std::unique_ptr<VehicleNode> VehicleNode::open(VehicleNodeOptions options, std::string& error) {
  auto participant = Participant::open(options.domain, options.config_xml, error);
  if (!participant) return nullptr;
  auto tasks = Reader<TaskStateMsg>::open(*participant, kTaskStateType, kTaskStateTopic,
                                          task_state_qos(), error);
  if (!tasks) return nullptr;
  auto in = Reader<AgentMessageMsg>::open(*participant, kAgentMessageType, kAgentMessageTopic,
                                          agent_message_reader_qos(), error);
  if (!in) return nullptr;
  auto out = Writer<AgentMessageMsg>::open(*participant, kAgentMessageType, kAgentMessageTopic,
                                           agent_message_qos(), error);
  if (!out) return nullptr;
  auto reports = Writer<TaskReportMsg>::open(*participant, kTaskReportType, kTaskReportTopic,
                                             task_report_writer_qos(options.lease_seconds),
                                             error);
  if (!reports) return nullptr;
  auto resources = Writer<ResourceStateMsg>::open(*participant, kResourceStateType,
                                                  kResourceStateTopic, resource_state_qos(), error);
  if (!resources) return nullptr;
  auto endpoints = std::unique_ptr<Endpoints>(new Endpoints{
      std::move(*participant), std::move(*tasks), std::move(*in), std::move(*out),
      std::move(*reports), std::move(*resources)});
  return std::unique_ptr<VehicleNode>(new VehicleNode(std::move(options), std::move(endpoints)));
}

VehicleNode::VehicleNode(VehicleNodeOptions options, std::unique_ptr<Endpoints> endpoints)
    : options_(std::move(options)),
      endpoints_(std::move(endpoints)),
      start_(std::chrono::steady_clock::now()),
      duplicates_(start_incarnation(), options_.duplicate_confirm_seconds, options_.lease_seconds),
      rng_(options_.seed),
      fleet_(sim::LocalFrame(options_.vehicle.position.lat, options_.vehicle.position.lon, 0)) {
  const sim_runner::VehicleSpec& v = options_.vehicle;
  fleet_.join_at(v.id, v.position, v.yaw_degrees, v.params);
  // Peers are judged by the lease, as the engine judges vehicles, not by the simulator's
  // 1.5 x task time + 5 s: a process that dies is noticed in wall seconds.
  ccs::ProtocolOptions protocol;
  protocol.allocator = options_.allocator;
  protocol.timeout_factor = 0;
  protocol.timeout_margin_seconds = agent_timeout();
  const sim::Vehicle& self = fleet_.vehicles().front();
  agent_ = std::make_unique<ccs::ProtocolAgent>(
      ccs::Agent{v.id, self.pose(), v.params.speed, v.params.turn_radius}, book_, model_, protocol,
      ccs::Epoch{-1, {v.id}, {}}, 0.0);
}

VehicleNode::~VehicleNode() = default;

double VehicleNode::now() const { return options_.speed * wall_seconds(); }

double VehicleNode::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double VehicleNode::agent_timeout() const { return options_.lease_seconds * options_.speed; }

bool VehicleNode::dropped() {
  if (options_.drop <= 0) return false;
  return std::uniform_real_distribution<double>(0, 1)(rng_) < options_.drop;
}

bool VehicleNode::engine_open(const std::string& task) const {
  const auto it = tasks_.find(task);
  return it != tasks_.end() && !ir::is_terminal(it->second.status) && book_.contains(task);
}

void VehicleNode::read_tasks() {
  std::optional<ir::TaskState> latest;
  dds_instance_handle_t writer = 0;
  endpoints_->tasks.take([&](const TaskStateMsg& msg, const dds_sample_info_t& info) {
    if (!info.valid_data || dropped()) return;
    latest = decode(msg);
    writer = info.publication_handle;
  });
  if (!latest) return;
  log_task_state_writer(writer, latest->tasks.size());
  sim::Vehicle& self = fleet_.vehicles().front();
  for (ir::TaskRecord& r : latest->tasks) {
    if (ir::is_terminal(r.status)) {
      done_.erase(r.id);  // the engine has it
    } else if (r.definition) {
      const auto known = tasks_.find(r.id);
      sim::TaskGeometry geometry = sim::task_geometry(*r.definition, fleet_.frame());
      const bool updated = known != tasks_.end() && known->second.definition &&
                           book_.contains(r.id) &&
                           !sim::same_flight(*known->second.definition, *r.definition);
      if (updated && self.replace_geometry(r.id, geometry) && started_ && started_->task == r.id) {
        started_.reset();  // a mission update: re-estimated from here
      }
      book_[r.id] = std::move(geometry);
    }
    tasks_[r.id] = std::move(r);
  }
  // Tasks that left the Task_State (none do: the engine keeps every task) stay known.
}

void VehicleNode::fly(double now) {
  const double dt = now - fleet_.time();
  if (dt <= 0) return;
  for (const sim::VehicleEvent& e : fleet_.step(dt)) {
    task_changed_ = true;
    if (e.kind == sim::VehicleEventKind::TaskStarted) {
      if (options_.log != nullptr) *options_.log << fmt::format("{}: flying {}\n", id(), e.task_id);
      continue;
    }
    done_.insert(e.task_id);
    started_.reset();
    if (options_.log != nullptr) *options_.log << fmt::format("{}: done {}\n", id(), e.task_id);
  }
  if (options_.log != nullptr) options_.log->flush();
}

std::vector<AgentWire> VehicleNode::read_messages(double now) {
  std::vector<AgentWire> messages;
  const double wall = wall_seconds();
  endpoints_->messages_in.take([&](const AgentMessageMsg& msg, const dds_sample_info_t& info) {
    if (!info.valid_data || dropped()) return;
    AgentWire wire = decode(msg, fleet_.frame());
    if (options_.deaf_to.contains(wire.message.sender)) return;
    if (wire.message.sender == id()) {  // another process with this id (its own are not read)
      duplicates_.heard(wire.incarnation, wall);
      return;
    }
    Peer& peer = peers_[wire.message.sender];
    peer.heard = now;
    peer.flying = wire.flying;
    peer.done = wire.done;
    read_relays(wire, now);
    messages.push_back(std::move(wire));
  });
  return messages;
}

// What a peer relays of the members it hears that some member does not: their flights,
// as of `age_seconds` ago, for the open view (every vehicle's must agree). The agent
// takes the rest of each relay. (decode has dropped relays that do not fit the epoch.)
void VehicleNode::read_relays(const AgentWire& wire, double now) {
  if (wire.message.links == nullptr) return;
  const std::vector<std::string>& members = wire.message.epoch->members;
  const std::vector<ccs::Relay>& relays = wire.message.links->relays;
  for (std::size_t k = 0; k < relays.size() && k < wire.relayed.size(); ++k) {
    const ccs::Relay& r = relays[k];
    const std::string& member = members[static_cast<std::size_t>(r.member_index)];
    if (member == id()) continue;
    Peer& peer = peers_[member];
    const double at = now - r.age_seconds;
    if (at <= std::max(peer.heard, peer.relayed)) continue;
    peer.relayed = at;
    peer.flying = wire.relayed[k].flying;
    peer.done = wire.relayed[k].done;
  }
}

void VehicleNode::log_peers(double now) {
  if (options_.log == nullptr) return;
  bool wrote = false;
  for (auto& [peer_id, peer] : peers_) {
    const bool hearing = heard_lately(peer, now);
    if (hearing == peer.hearing) continue;
    peer.hearing = hearing;
    *options_.log << fmt::format("{}: {} {}\n", id(), hearing ? "hears" : "no longer hears",
                                 peer_id);
    wrote = true;
  }
  if (wrote) options_.log->flush();
}

void VehicleNode::log_task_state_writer(dds_instance_handle_t writer, std::size_t tasks) {
  if (options_.log == nullptr || task_writers_.contains(writer) ||
      task_writers_.size() >= kMostLoggedTaskWriters) {
    return;
  }
  task_writers_.insert(writer);
  *options_.log << fmt::format("{}: reads the Task_State of writer {} ({} tasks{})\n", id(),
                               matched_writer_guid(endpoints_->tasks.get(), writer), tasks,
                               task_writers_.size() > 1 ? "; another writer" : "");
  options_.log->flush();
}

void VehicleNode::log_open_view() {
  if (options_.log == nullptr || open_ == logged_open_) return;
  const double wall = wall_seconds();
  if (wall < open_view_logged_at_ + kOpenViewLogSeconds) return;  // a later round says it
  *options_.log << fmt::format("{}: open tasks ({}): {}", id(), open_.size(), fmt::join(open_, " "));
  if (open_view_changes_ > 1) *options_.log << fmt::format(" ({} changes)", open_view_changes_);
  *options_.log << "\n";
  options_.log->flush();
  logged_open_ = open_;
  open_view_logged_at_ = wall;
  open_view_changes_ = 0;
}

// Within the agent's own timeout, so a dead peer's task reopens here in the round its
// agent leaves it out of the epoch. (The epoch the reopened task starts still names the
// dead peer, for the rest of that round; it no longer grants it a fresh timeout, since a
// member's silence counts from when it was last heard: ProtocolAgent, docs/CCS.md.)
bool VehicleNode::heard_lately(const Peer& peer, double now) const {
  return now - peer.heard <= agent_timeout();
}

bool VehicleNode::known_lately(const Peer& peer, double now) const {
  return now - std::max(peer.heard, peer.relayed) <= agent_timeout();
}

// Two vehicles fly one task only when each took it before hearing that the other had (a
// vehicle that planned alone before it discovered the others, or one that was silent
// for the lease and resumed); the one of the lesser id keeps it, and a task a peer has
// done is given up. Both sides decide alike from what they hear, so exactly one flies on.
std::optional<std::string> VehicleNode::own_flight(double now) const {
  const auto flying = fleet_.vehicles().front().current_task();
  if (!flying || !engine_open(*flying) || done_.contains(*flying)) return std::nullopt;
  for (const auto& [peer, p] : peers_) {
    if (!known_lately(p, now)) continue;
    const bool done = std::find(p.done.begin(), p.done.end(), *flying) != p.done.end();
    if (done || (p.flying == *flying && peer < id())) return std::nullopt;
  }
  return flying;
}

// Every vehicle computes the same view from the same Task_State and the same messages:
// the open tasks less those done or being flown by a vehicle still heard.
std::vector<std::string> VehicleNode::open_view(double now) const {
  std::set<std::string> taken(done_.begin(), done_.end());
  const sim::Vehicle& self = fleet_.vehicles().front();
  if (const auto flying = self.current_task()) taken.insert(*flying);
  for (const auto& [peer, p] : peers_) {
    if (!known_lately(p, now)) continue;
    if (!p.flying.empty()) taken.insert(p.flying);
    taken.insert(p.done.begin(), p.done.end());
  }
  std::vector<std::string> open;
  for (const auto& [id, r] : tasks_) {
    if (engine_open(id) && !taken.contains(id)) open.push_back(id);
  }
  return open;
}

void VehicleNode::bid(double now, const std::vector<AgentWire>& messages) {
  const sim::Vehicle& self = fleet_.vehicles().front();
  agent_->set_pose(self.pose());
  // The task being flown stays this vehicle's: bids go on from where it ends.
  const auto flying = own_flight(now);
  if (flying) {
    if (!started_ || started_->task != *flying) {
      const ccs::Agent a{id(), self.pose(), self.params().speed, self.params().turn_radius};
      const ccs::StepCost cost = model_.append(a, self.pose(), book_.at(*flying));
      started_ = Started{*flying, now, cost.cost / self.params().speed, cost.end,
                         ccs::never_ends(book_.at(*flying).kind)};
    }
    agent_->set_started(started_->end, std::max(0.0, started_->seconds - (now - started_->start)),
                        started_->closed);
  } else if (started_) {
    // It gave up the step it had started, which did not end (a peer flies it or has done
    // it, or the engine no longer has it open): its plans start here and now.
    agent_->give_up_started(now);
    started_.reset();
  } else {
    agent_->clear_started();
  }
  std::vector<std::string> view = open_view(now);
  if (view != open_) ++open_view_changes_;
  open_ = std::move(view);
  log_open_view();
  agent_->set_tasks(open_, now);
  for (const AgentWire& w : messages) agent_->receive(w.message, now);
  agent_->update(now);

  AgentWire wire;
  wire.message = agent_->message(now);
  const sim::GeoPosition geo = fleet_.frame().to_geo(self.pose().position);
  wire.lat = geo.lat;
  wire.lon = geo.lon;
  wire.yaw_degrees = sim::yaw_degrees_from_heading(self.pose().heading);
  wire.flying = flying.value_or("");
  wire.done.assign(done_.begin(), done_.end());
  if (wire.message.links != nullptr) {
    for (const ccs::Relay& r : wire.message.links->relays) {
      const auto peer = peers_.find(wire.message.epoch->members[r.member_index]);
      wire.relayed.push_back(peer == peers_.end() ? AgentWire::RelayedFlight{}
                                                  : AgentWire::RelayedFlight{peer->second.flying,
                                                                             peer->second.done});
    }
  }
  wire.incarnation = incarnation();
  OwnedSample<AgentMessageMsg> sample(kAgentMessageType);
  encode(wire, fleet_.frame(), *sample);
  endpoints_->messages_out.write(sample.value());
}

void VehicleNode::assign_plan(double now) {
  sim::Vehicle& self = fleet_.vehicles().front();
  std::vector<std::string> ids;
  const auto flying = own_flight(now);
  const bool keeps_flying = flying.has_value();
  if (keeps_flying) ids.push_back(*flying);
  const auto current = self.current_task();
  if (current && !keeps_flying && engine_open(*current) && !done_.contains(*current) &&
      options_.log != nullptr) {
    *options_.log << fmt::format("{}: gave up {} (another vehicle flies it or has done it)\n",
                                 id(), *current);
  }
  if (!(keeps_flying && started_ && started_->closed)) {
    for (const ccs::Claim& c : agent_->claims()) {
      if (c.agent != id() || !std::binary_search(open_.begin(), open_.end(), c.task)) continue;
      if (std::find(ids.begin(), ids.end(), c.task) == ids.end()) ids.push_back(c.task);
    }
  }
  if (ids == self.plan_ids()) return;
  std::vector<sim::PlannedTask> plan;
  for (const std::string& t : ids) plan.push_back(sim::PlannedTask{t, book_.at(t)});
  self.assign_plan(std::move(plan));
  task_changed_ = true;
}

void VehicleNode::report(double now) {
  const sim::Vehicle& self = fleet_.vehicles().front();
  TaskReport r;
  r.vehicle = id();
  r.send_time = now;
  r.epoch = agent_->epoch().number;
  r.settled = agent_->complete();
  const auto flying = own_flight(now);
  double previous = 0;
  if (flying) {
    r.flying = *flying;
    const double seconds =
        started_ ? std::max(0.0, started_->seconds - (now - started_->start)) : 0.0;
    r.plan.push_back(PlanStep{*flying, 0, seconds * self.params().speed});
    previous = seconds;
  }
  if (r.settled) {
    settled_plan_.clear();
    for (const ccs::Claim& c : agent_->claims()) {
      if (c.agent != id() || !std::binary_search(open_.begin(), open_.end(), c.task)) continue;
      settled_plan_.push_back(PlanStep{c.task, 0, (c.bid - previous) * self.params().speed});
      previous = c.bid;
    }
  }
  for (const PlanStep& s : settled_plan_) {
    if (s.task == r.flying || !engine_open(s.task) || done_.contains(s.task)) continue;
    r.plan.push_back(PlanStep{s.task, static_cast<int>(r.plan.size()), s.cost});
  }
  r.done.assign(done_.begin(), done_.end());
  r.incarnation = incarnation();

  // Written when it changes and at least every half lease; liveliness asserted each round.
  // While a later process with this id is heard, every round (report and RESOURCE), so
  // that the latest sample of this id the engine has is this process's.
  const bool rewrite = duplicates_.later_heard(wall_seconds());
  const auto wall = std::chrono::steady_clock::now();
  const bool same = r.epoch == last_report_.epoch && r.settled == last_report_.settled &&
                    r.flying == last_report_.flying && r.done == last_report_.done &&
                    r.plan.size() == last_report_.plan.size() &&
                    std::equal(r.plan.begin(), r.plan.end(), last_report_.plan.begin(),
                               [](const PlanStep& a, const PlanStep& b) {
                                 return a.task == b.task && a.step == b.step;
                               });
  if (rewrite || !same ||
      std::chrono::duration<double>(wall - last_report_write_).count() >=
          options_.lease_seconds / 2) {
    OwnedSample<TaskReportMsg> sample(kTaskReportType);
    encode(r, *sample);
    endpoints_->reports.write(sample.value());
    last_report_ = std::move(r);
    last_report_write_ = wall;
  } else {
    dds_assert_liveliness(endpoints_->reports.get());
  }

  if (rewrite || task_changed_ || now >= next_resource_) {
    ir::ResourceState state{id(), now, {self.resource_record(fleet_.frame())}};
    OwnedSample<ResourceStateMsg> sample(kResourceStateType);
    encode(state, *sample);
    endpoints_->resources.write(sample.value());
    next_resource_ = now + 1.0;
    task_changed_ = false;
  }
}

void VehicleNode::round() {
  if (yielded_to_) return;
  const double t = now();
  read_tasks();
  fly(t);
  const std::vector<AgentWire> messages = read_messages(t);
  log_peers(t);
  yielded_to_ = duplicates_.earlier_alive(wall_seconds());
  if (yielded_to_) return;  // writes nothing more
  bid(t, messages);
  assign_plan(t);
  report(t);
}

void VehicleNode::run(const std::atomic<bool>& stop) {
  const double wall_round = std::max(kMinRoundWallSeconds, options_.round_seconds / options_.speed);
  auto next = std::chrono::steady_clock::now();
  while (!stop.load() && !yielded_to_) {
    round();
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(wall_round));
    const auto wall = std::chrono::steady_clock::now();
    if (next < wall) next = wall;  // late: no burst of rounds to catch up
    std::this_thread::sleep_until(next);
  }
}

}  // namespace csl::dds
