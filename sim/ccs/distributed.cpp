#include "sim/ccs/distributed.h"

#include <algorithm>

namespace csl::ccs {

DistributedCcs::DistributedCcs(TaskBook tasks, const CostModel& model,
                               const std::vector<Agent>& initial, ProtocolOptions protocol,
                               NetworkOptions network)
    : tasks_(std::move(tasks)), model_(model), protocol_(protocol), network_(network) {
  Epoch epoch;
  for (const Agent& a : initial) epoch.members.push_back(a.id);
  std::sort(epoch.members.begin(), epoch.members.end());
  for (const auto& [id, geometry] : tasks_) epoch.tasks.push_back(id);
  const auto shared = std::make_shared<const Epoch>(std::move(epoch));  // one for all
  for (const Agent& a : initial) {
    network_.attach(a.id);
    agents_.push_back(
        std::make_unique<ProtocolAgent>(a, tasks_, model_, protocol_, shared, now()));
  }
}

void DistributedCcs::join(const Agent& agent) {
  Epoch alone{-1, {agent.id}, {}};
  for (const auto& [id, geometry] : tasks_) alone.tasks.push_back(id);
  network_.attach(agent.id);
  agents_.push_back(std::make_unique<ProtocolAgent>(agent, tasks_, model_, protocol_,
                                                    std::move(alone), now()));
}

void DistributedCcs::silence(const std::string& agent) {
  network_.detach(agent);
  std::erase_if(agents_, [&](const auto& a) { return a->id() == agent; });
}

void DistributedCcs::run_round() {
  const double t = now();
  for (auto& a : agents_) {
    network_.for_each_due(a->id(), round_, [&](const AgentMessage& m) { a->receive(m, t); });
    a->update(t);
  }
  for (auto& a : agents_) network_.broadcast(a->message(t), round_);
  ++round_;
}

bool DistributedCcs::run_until_converged(int max_rounds) {
  for (int i = 0; i < max_rounds; ++i) {
    if (converged()) return true;
    run_round();
  }
  return converged();
}

bool DistributedCcs::converged() const {
  if (agents_.empty()) return true;
  std::vector<std::string> live;
  for (const auto& a : agents_) live.push_back(a->id());
  std::sort(live.begin(), live.end());
  const ProtocolAgent& first = *agents_.front();
  if (first.epoch().members != live || !first.complete()) return false;
  for (const auto& a : agents_) {
    if (!same_epoch(a->shared_epoch(), first.shared_epoch()) || !a->complete()) return false;
    if (a->decided() != nullptr && a->decided() == first.decided()) continue;  // one object
    if (a->claims().size() != first.claims().size()) return false;
    for (std::size_t i = 0; i < first.claims().size(); ++i) {
      if (a->claims()[i].task != first.claims()[i].task ||
          a->claims()[i].agent != first.claims()[i].agent) {
        return false;
      }
    }
  }
  return true;
}

const std::vector<Claim>& DistributedCcs::claims() const {
  static const std::vector<Claim> kNone;
  return agents_.empty() ? kNone : agents_.front()->claims();
}

std::map<std::string, std::vector<std::string>> DistributedCcs::plans() const {
  std::map<std::string, std::vector<std::string>> out;
  if (agents_.empty()) return out;
  for (const std::string& m : agents_.front()->epoch().members) out[m];
  for (const Claim& c : claims()) out[c.agent].push_back(c.task);
  return out;
}

}  // namespace csl::ccs
