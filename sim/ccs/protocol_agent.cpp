#include "sim/ccs/protocol_agent.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace csl::ccs {

ProtocolAgent::ProtocolAgent(Agent self, const TaskBook& tasks, const CostModel& model,
                             ProtocolOptions options, Epoch initial, double now)
    : ProtocolAgent(std::move(self), tasks, model, options,
                    std::make_shared<const Epoch>(std::move(initial)), now) {}

ProtocolAgent::ProtocolAgent(Agent self, const TaskBook& tasks, const CostModel& model,
                             ProtocolOptions options, SharedEpoch initial, double now)
    : self_(std::move(self)), tasks_(tasks), model_(model), options_(options) {
  adopt(std::move(initial), now);
}

bool ProtocolAgent::is_member(const std::string& agent) const {
  return std::binary_search(epoch_->members.begin(), epoch_->members.end(), agent);
}

void ProtocolAgent::adopt(SharedEpoch epoch, double now) {
  epoch_ = std::move(epoch);
  claims_.clear();
  bids_.clear();
  all_empty_ = false;
  epoch_pose_ = self_.pose;
  epoch_started_ = started_;
  for (const std::string& m : epoch_->members) {
    double& heard = heard_[m].last;
    heard = std::max(heard, now);  // a grace period for members this agent had not heard
    joiners_.erase(m);
  }
}

void ProtocolAgent::set_started(const sim::Pose& end, double busy_seconds, bool closed) {
  started_ = Started{end, busy_seconds, closed};
}

void ProtocolAgent::set_tasks(std::vector<std::string> open_tasks, double now) {
  std::sort(open_tasks.begin(), open_tasks.end());
  if (open_tasks == epoch_->tasks) return;
  adopt(std::make_shared<const Epoch>(
            Epoch{epoch_->number + 1, epoch_->members, std::move(open_tasks)}),
        now);
}

void ProtocolAgent::receive(const AgentMessage& m, double now) {
  heard_[m.sender] = Heard{now, m.current_task_seconds};
  if (!is_member(m.sender)) joiners_.insert(m.sender);
  if (m.epoch != epoch_) {
    if (*epoch_ < *m.epoch) adopt(m.epoch, now);
    if (!(*m.epoch == *epoch_)) return;
    // Equal epochs made by two agents: hold one of the two objects (the one at the lower
    // address, so that all agents end up sharing one), which only saves comparisons.
    if (std::less<>{}(m.epoch.get(), epoch_.get())) epoch_ = m.epoch;
  }
  if (m.claims.size() > claims_.size()) {
    claims_ = m.claims;
    bids_.clear();
    all_empty_ = false;
  }
  if (m.claims.size() == claims_.size()) {
    for (const Bid& b : m.bids) {
      if (bids_.size() == epoch_->members.size()) break;  // nothing left to learn
      if (is_member(b.agent)) bids_.emplace(b.agent, b);
    }
  }
}

bool ProtocolAgent::timed_out(const std::string& agent, double now) const {
  if (agent == self_.id) return false;
  const auto heard = heard_.find(agent);
  if (heard == heard_.end()) return true;
  return now - heard->second.last >
         options_.timeout_factor * heard->second.seconds + options_.timeout_margin_seconds;
}

void ProtocolAgent::update(double now) {
  std::vector<std::string> view;
  for (const std::string& m : epoch_->members) {
    if (!timed_out(m, now)) view.push_back(m);
  }
  for (const std::string& j : joiners_) {
    if (!timed_out(j, now)) view.push_back(j);
  }
  if (!is_member(self_.id)) view.push_back(self_.id);
  std::sort(view.begin(), view.end());
  view.erase(std::unique(view.begin(), view.end()), view.end());
  if (view != epoch_->members) {
    adopt(std::make_shared<const Epoch>(Epoch{epoch_->number + 1, std::move(view), epoch_->tasks}),
          now);
  }

  while (!complete()) {
    if (!bids_.contains(self_.id)) bids_.emplace(self_.id, own_bid());
    if (bids_.size() < epoch_->members.size()) break;
    const Bid* winner = nullptr;
    for (const auto& [agent, bid] : bids_) {  // map order: agent id
      if (bid.task.empty()) continue;
      if (winner == nullptr || bid.bid < winner->bid) winner = &bid;
    }
    if (winner == nullptr) {
      all_empty_ = true;
      break;
    }
    const int step = static_cast<int>(std::count_if(
        claims_.begin(), claims_.end(), [&](const Claim& c) { return c.agent == winner->agent; }));
    claims_.push_back(Claim{winner->task, winner->agent, winner->bid, step});
    bids_.clear();
  }
}

std::vector<std::string> ProtocolAgent::open_tasks() const {
  std::set<std::string> claimed;
  for (const Claim& c : claims_) claimed.insert(c.task);
  std::vector<std::string> open;
  for (const std::string& t : epoch_->tasks) {
    if (!claimed.contains(t) && tasks_.contains(t)) open.push_back(t);
  }
  return open;
}

Bid ProtocolAgent::own_bid() const {
  // The agent's plan so far, costed exactly as greedy_allocate costs it.
  sim::Pose end = epoch_pose_;
  double time = 0;
  if (epoch_started_) {
    if (epoch_started_->closed) return Bid{self_.id, {}, 0};
    end = epoch_started_->end;
    time = epoch_started_->busy_seconds;
  }
  for (const Claim& c : claims_) {
    if (c.agent != self_.id) continue;
    const sim::TaskGeometry& g = tasks_.at(c.task);
    if (never_ends(g.kind)) return Bid{self_.id, {}, 0};  // closed
    const StepCost s = model_.append(self_, end, g);
    time = time + s.cost / self_.speed;
    end = s.end;
  }
  Bid best{self_.id, {}, std::numeric_limits<double>::infinity()};
  for (const std::string& t : open_tasks()) {  // id order: the first least wins
    const StepCost s = model_.append(self_, end, tasks_.at(t));
    const double bid = time + s.cost / self_.speed;
    if (bid < best.bid) best = Bid{self_.id, t, bid};
  }
  if (best.task.empty()) best.bid = 0;
  return best;
}

bool ProtocolAgent::complete() const {
  return all_empty_ || claims_.size() >= epoch_->tasks.size() || open_tasks().empty();
}

AgentMessage ProtocolAgent::message(double now) const {
  AgentMessage m;
  m.sender = self_.id;
  m.send_time = now;
  m.epoch = epoch_;
  m.claims = claims_;
  for (const auto& [agent, bid] : bids_) m.bids.push_back(bid);
  m.pose = self_.pose;
  // The heartbeat's expected time to finish the first step: the started one, if any.
  if (epoch_started_) {
    m.current_task_seconds = epoch_started_->busy_seconds;
    return m;
  }
  for (const Claim& c : claims_) {
    if (c.agent == self_.id) {
      m.current_task_seconds = c.bid;
      break;
    }
  }
  return m;
}

}  // namespace csl::ccs
