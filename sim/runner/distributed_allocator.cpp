// The distributed CCS in the simulator: each vehicle runs its own ProtocolAgent
// (sim/ccs/protocol_agent.h), computes its own bids and agrees with the others only
// through AgentMessages over a SimNetwork with latency and loss. Each vehicle flies what
// its own agent agreed; the engine is told what the settled agents agreed.
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "ir/state_vocabulary.h"
#include "sim/ccs/dubins_cost_model.h"
#include "sim/ccs/task_updates.h"
#include "sim/runner/allocator.h"

namespace csl::sim_runner {
namespace {

class DistributedAllocator final : public Allocator {
 public:
  explicit DistributedAllocator(DistributedOptions options)
      : options_(options), network_(options.network) {}

  void set_tasks(const OpenTasks& open) override {
    open_ = open;
    // Agents keep a reference to the book: definitions are added or replaced, never removed.
    for (const auto& [id, task] : open_) book_[id] = task.geometry;
  }
  void heartbeat(double /*now*/, const VehicleStatus& status) override {
    heard_[status.id] = status;
  }
  void task_done(const std::string& task, double now) override {
    done_.insert(task);
    updates_.done(task, published(task), now);
  }
  void step(double now) override;
  [[nodiscard]] std::vector<std::string> plan(const std::string& vehicle) const override;
  [[nodiscard]] std::vector<ir::TaskRecord> take_task_updates() override {
    return updates_.take();
  }
  [[nodiscard]] std::string describe() const override {
    return fmt::format("distributed protocol: {} rounds, {} messages delivered or lost, {} "
                       "lost ({:.0f}% loss, latency {} rounds)",
                       round_, network_.sent(), network_.lost(), 100 * options_.network.loss,
                       options_.network.latency_rounds);
  }

 private:
  void update_members(double now);
  void run_rounds(double now);
  void report(double now);
  [[nodiscard]] std::vector<std::string> own_claims(const ccs::ProtocolAgent& agent) const;
  [[nodiscard]] bool is_open(const std::string& task) const {
    return open_.contains(task) && !done_.contains(task);
  }
  [[nodiscard]] const ir::TaskRecord* published(const std::string& task) const {
    const auto it = open_.find(task);
    return it == open_.end() ? nullptr : &it->second.record;
  }

  DistributedOptions options_;
  ccs::DubinsCostModel model_;
  ccs::SimNetwork network_;
  ccs::TaskBook book_;
  OpenTasks open_;
  std::set<std::string> done_;
  std::map<std::string, VehicleStatus> heard_;  // this cycle's heartbeats
  std::map<std::string, VehicleStatus> status_;  // the last heartbeat of each live agent
  std::map<std::string, std::unique_ptr<ccs::ProtocolAgent>> agents_;
  std::map<std::string, std::string> flying_;  // task -> the vehicle flying it
  int round_ = 0;
  bool first_step_ = true;
  ccs::TaskUpdates updates_;
};

void DistributedAllocator::update_members(double now) {
  // A vehicle that sent no heartbeat is gone: its agent stops with it (the others notice
  // by their timeouts).
  for (auto it = agents_.begin(); it != agents_.end();) {
    if (heard_.contains(it->first)) {
      ++it;
      continue;
    }
    network_.detach(it->first);
    status_.erase(it->first);
    it = agents_.erase(it);
  }
  flying_.clear();
  for (const auto& [id, s] : heard_) {
    if (s.flying && is_open(*s.flying)) flying_[*s.flying] = id;
  }
  std::vector<std::string> open;
  for (const auto& [id, task] : open_) {
    if (!done_.contains(id) && !flying_.contains(id)) open.push_back(id);
  }
  // The first vehicles start together in epoch 0; later ones join alone (epoch -1).
  ccs::Epoch initial{first_step_ ? 0 : -1, {}, open};
  if (first_step_) {
    for (const auto& [id, s] : heard_) initial.members.push_back(id);
  }
  const auto shared_initial = std::make_shared<const ccs::Epoch>(initial);  // one for all
  for (const auto& [id, s] : heard_) {
    status_[id] = s;
    if (agents_.contains(id)) continue;
    ccs::SharedEpoch epoch = shared_initial;
    if (!first_step_) epoch = std::make_shared<const ccs::Epoch>(ccs::Epoch{-1, {id}, open});
    network_.attach(id);
    agents_[id] = std::make_unique<ccs::ProtocolAgent>(
        ccs::Agent{id, s.pose, s.speed, s.turn_radius}, book_, model_, options_.protocol,
        std::move(epoch), now);
  }
  first_step_ = false;
  for (auto& [id, agent] : agents_) {
    const VehicleStatus& s = status_.at(id);
    agent->set_pose(s.pose);
    if (s.flying && flying_.contains(*s.flying)) {
      agent->set_started(s.flying_end, s.flying_seconds, s.flying_closed);
    } else {
      agent->clear_started();
    }
    agent->set_tasks(open, now);
  }
  heard_.clear();
}

void DistributedAllocator::run_rounds(double now) {
  const double dt = options_.network.round_seconds;
  for (int r = options_.rounds_per_step - 1; r >= 0; --r) {
    const double t = now - r * dt;
    for (auto& [id, agent] : agents_) {
      network_.for_each_due(id, round_,
                            [&](const ccs::AgentMessage& m) { agent->receive(m, t); });
      agent->update(t);
    }
    for (auto& [id, agent] : agents_) network_.broadcast(agent->message(t), round_);
    ++round_;
  }
}

void DistributedAllocator::step(double now) {
  update_members(now);
  run_rounds(now);
  report(now);
}

std::vector<std::string> DistributedAllocator::own_claims(const ccs::ProtocolAgent& agent) const {
  std::vector<std::string> ids;
  for (const ccs::Claim& c : agent.claims()) {
    if (c.agent == agent.id() && is_open(c.task) && !flying_.contains(c.task)) {
      ids.push_back(c.task);
    }
  }
  return ids;
}

std::vector<std::string> DistributedAllocator::plan(const std::string& vehicle) const {
  std::vector<std::string> ids;
  const auto s = status_.find(vehicle);
  const auto a = agents_.find(vehicle);
  if (s == status_.end() || a == agents_.end()) return ids;
  if (s->second.flying && flying_.contains(*s->second.flying)) {
    ids.push_back(*s->second.flying);
    if (s->second.flying_closed) return ids;
  }
  for (std::string& id : own_claims(*a->second)) ids.push_back(std::move(id));
  return ids;
}

// What the engine is told: the started tasks; the claims of the agents that settled
// (in the greatest epoch, allocation complete); todo for tasks nobody settled claims
// once all agents agree, or whose agent is no longer a member.
void DistributedAllocator::report(double now) {
  const ccs::SharedEpoch* latest_shared = nullptr;
  for (const auto& [id, agent] : agents_) {
    const ccs::SharedEpoch& e = agent->shared_epoch();
    if (latest_shared == nullptr || (*latest_shared != e && **latest_shared < *e)) latest_shared = &e;
  }
  const ccs::Epoch* latest = latest_shared == nullptr ? nullptr : latest_shared->get();
  std::map<std::string, ir::TaskRecord> desired;
  bool all_settled = true;
  for (const auto& [id, agent] : agents_) {
    const bool settled = ccs::same_epoch(agent->shared_epoch(), *latest_shared) && agent->complete();
    all_settled = all_settled && settled;
    if (!settled) continue;
    const VehicleStatus& s = status_.at(id);
    double previous = s.flying && flying_.contains(*s.flying) ? s.flying_seconds : 0;
    const std::vector<std::string> ids = plan(id);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      ir::TaskRecord r = open_.at(ids[k]).record;
      double cost = r.cost;
      for (const ccs::Claim& c : agent->claims()) {
        if (c.task != ids[k]) continue;
        cost = (c.bid - previous) * s.speed;  // bids are completion times
        previous = c.bid;
      }
      ir::set_assigned(r, id, static_cast<int>(k), cost);
      desired[r.id] = std::move(r);
    }
  }
  for (const auto& [task, vehicle] : flying_) {  // started tasks stay with their vehicle
    ir::TaskRecord r = open_.at(task).record;
    const VehicleStatus& s = status_.at(vehicle);
    ir::set_assigned(r, vehicle, 0, s.flying_seconds * s.speed);
    desired[task] = std::move(r);
  }
  for (const auto& [id, task] : open_) {
    if (done_.contains(id) || desired.contains(id)) continue;
    const ir::TaskRecord* last = updates_.last(id);
    const bool agent_gone =
        last != nullptr && !last->agent_id.empty() &&
        (latest == nullptr ||
         !std::binary_search(latest->members.begin(), latest->members.end(), last->agent_id));
    if (!all_settled && !agent_gone) continue;
    ir::TaskRecord r = task.record;
    ir::set_todo(r);
    desired[id] = std::move(r);
  }
  for (const auto& [id, r] : desired) updates_.report(r, published(id), now);
}

}  // namespace

std::unique_ptr<Allocator> make_distributed_allocator(DistributedOptions options) {
  return std::make_unique<DistributedAllocator>(options);
}

}  // namespace csl::sim_runner
