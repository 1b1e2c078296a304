#include "sim/ccs/protocol_agent.h"

#include <algorithm>
#include <bit>
#include <compare>
#include <functional>
#include <limits>
#include <map>

namespace csl::ccs {
namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();

}  // namespace

ProtocolAgent::ProtocolAgent(Agent self, const TaskBook& tasks, const CostModel& model,
                             ProtocolOptions options, Epoch initial, double now)
    : ProtocolAgent(std::move(self), tasks, model, options,
                    std::make_shared<const Epoch>(std::move(initial)), now) {}

ProtocolAgent::ProtocolAgent(Agent self, const TaskBook& tasks, const CostModel& model,
                             ProtocolOptions options, SharedEpoch initial, double now)
    : self_(std::move(self)), tasks_(tasks), model_(model), options_(options),
      link_window_start_(now) {
  adopt(std::move(initial), now);
}

bool ProtocolAgent::is_member(const std::string& agent) const {
  return std::binary_search(epoch_->members.begin(), epoch_->members.end(), agent);
}

void ProtocolAgent::adopt(SharedEpoch epoch, double now) {
  // What was heard from the old members goes back to the map, then the new members'
  // entries come from it. Only a member this agent has never heard gets a grace period,
  // from now (it may not have reached this agent yet); one heard before keeps its time,
  // so its silence counts from when it was last heard: a fresh grace at every epoch
  // would keep a dead member in for as long as epochs follow each other within a
  // timeout (a Task_State that changes, a peer's task that reopens). The times members
  // were last heard through a relay (rare: a one-way link) are kept likewise.
  std::map<std::string, double> relayed;
  if (epoch_) {
    carry_lacks();
    for (std::size_t i = 0; i < member_heard_.size() && i < epoch_->members.size(); ++i) {
      Heard& h = heard_[epoch_->members[i]];
      if (member_heard_[i].last >= h.last) h = member_heard_[i];
      if (i < relayed_.size() && relayed_[i] > h.last) relayed[epoch_->members[i]] = relayed_[i];
    }
  }
  relayed_.clear();
  epoch_ = std::move(epoch);
  if (epoch_->members.size() > 1) fresh_ = false;
  claims_ = std::make_shared<const ClaimList>();
  bids_.clear();
  all_empty_ = false;
  lacking_since_.reset();
  epoch_pose_ = self_.pose;
  epoch_started_ = started_;
  member_heard_.assign(epoch_->members.size(), Heard{});
  self_index_ = -1;
  for (std::size_t i = 0; i < epoch_->members.size(); ++i) {
    const std::string& m = epoch_->members[i];
    if (m == self_.id) self_index_ = static_cast<int>(i);
    if (const auto it = heard_.find(m); it != heard_.end()) {
      member_heard_[i] = it->second;
      heard_.erase(it);
    } else {
      member_heard_[i].last = now;
    }
    joiners_.erase(m);
    if (const auto r = relayed.find(m); r != relayed.end()) {
      if (relayed_.empty()) relayed_.assign(epoch_->members.size(), kNever);
      relayed_[i] = r->second;
    }
  }
  // Only proposers collect start states (N of them each: kept to a few agents, so the
  // fleet's memory stays linear in N).
  const bool proposer = self_index_ >= 0 && self_index_ < proposers();
  states_.assign(proposer ? epoch_->members.size() : 0, StartState{});
  state_known_.assign(proposer ? epoch_->members.size() : 0, false);
  states_known_ = 0;
  if (proposer) {
    states_[self_index_] = own_start();
    state_known_[self_index_] = true;
    states_known_ = 1;
  }
  best_.reset();
  seen_ = 0;
  decided_ = false;
  const std::size_t words = (epoch_->members.size() + 63) / 64;
  lacking_.assign(self_index_ >= 0 ? words : 0, 0);
  lacking_before_ = lacking_;
  any_lacking_ = false;
  if (self_index_ >= 0) {
    for (auto it = carried_lacks_.begin(); it != carried_lacks_.end();) {
      const auto m = std::lower_bound(epoch_->members.begin(), epoch_->members.end(), it->first);
      if (m == epoch_->members.end() || *m != it->first) {
        ++it;  // not a member (yet): kept for an epoch that names it
        continue;
      }
      const auto i = static_cast<std::size_t>(m - epoch_->members.begin());
      (it->second ? lacking_ : lacking_before_)[i / 64] |= 1ull << (i % 64);
      any_lacking_ = true;
      it = carried_lacks_.erase(it);
    }
  }
  relay_starts_.clear();
  scan_members(now);
  refresh_relays(now);
}

StartState ProtocolAgent::own_start() const {
  StartState s;
  s.pose = epoch_pose_;
  s.speed = self_.speed;
  s.turn_radius = self_.turn_radius;
  if (epoch_started_) {
    s.started = true;
    s.started_end = epoch_started_->end;
    s.busy_seconds = epoch_started_->busy_seconds;
    s.closed = epoch_started_->closed;
  }
  return s;
}

int ProtocolAgent::proposers() const {
  return std::min(std::clamp(options_.proposers, 1, kMaxProposers),
                  static_cast<int>(epoch_->members.size()));
}

void ProtocolAgent::set_started(const sim::Pose& end, double busy_seconds, bool closed) {
  started_ = Started{end, busy_seconds, closed};
}

void ProtocolAgent::give_up_started(double now) {
  started_.reset();
  if (!epoch_started_) return;
  adopt(std::make_shared<const Epoch>(Epoch{epoch_->number + 1, epoch_->members, epoch_->tasks}),
        now);
}

void ProtocolAgent::set_tasks(std::vector<std::string> open_tasks, double now) {
  std::sort(open_tasks.begin(), open_tasks.end());
  if (!view_ || *view_ != open_tasks) view_ = open_tasks;  // no copy per round
  if (open_tasks == epoch_->tasks) return;
  adopt(std::make_shared<const Epoch>(
            Epoch{epoch_->number + 1, epoch_->members, std::move(open_tasks)}),
        now);
}

void ProtocolAgent::receive(const AgentMessage& m, double now) {
  const Heard heard{now, m.current_task_seconds};
  if (m.epoch == epoch_ && m.member_index >= 0 &&
      static_cast<std::size_t>(m.member_index) < member_heard_.size()) {
    member_heard_[m.member_index] = heard;  // the common case: one array store
  } else {
    const auto it = std::lower_bound(epoch_->members.begin(), epoch_->members.end(), m.sender);
    if (it != epoch_->members.end() && *it == m.sender) {
      member_heard_[it - epoch_->members.begin()] = heard;
    } else {
      heard_[m.sender] = heard;
      joiners_.insert(m.sender);
    }
  }
  if (m.epoch != epoch_) {
    if (*epoch_ < *m.epoch) {
      note_left_out(*m.epoch, now);
      // A new agent (a restarted process) adopting an epoch that names it as a member:
      // its former self may have bid, proposed or told its start state there, which some
      // peers still hold and what it says now differs, so it starts the next epoch.
      renew_ = renew_ || (fresh_ && std::binary_search(m.epoch->members.begin(),
                                                       m.epoch->members.end(), self_.id));
      adopt(m.epoch, now);
    }
    if (!(*m.epoch == *epoch_)) return;
    // Equal epochs made by two agents: hold one of the two objects (the one at the lower
    // address, so that all agents end up sharing one), which only saves comparisons.
    if (std::less<>{}(m.epoch.get(), epoch_.get())) epoch_ = m.epoch;
  }
  if (any_lacking_ || m.links != nullptr) [[unlikely]] {
    receive_links(m, now);
  }
  if (options_.allocator == AllocatorKind::Improved) {
    receive_plans(m);
    return;
  }
  // A message's bids are for the stage after its claims: they are taken only from a
  // sender whose claims are this agent's, claim for claim (the same length is not enough:
  // bids made after other claims would be mixed into this stage). Of two different lists
  // the one first in claims_order wins: the longer, or at one length the least; the agent
  // whose list loses adopts the sender's and drops its bids (for a stage it no longer
  // holds); the sender's list loses and its bids are ignored. This cannot oscillate: an
  // agent's list only ever moves to a longer one or, at its length, to a lesser one, so
  // it never returns to a list it left; the length is bounded (no stage is decided past
  // the epoch's tasks), so once no agent decides more, all that hear each other hold the
  // least of the longest lists. (Within one epoch two lists of one length do not differ
  // unless some member bid twice for one stage: docs/CCS.md, "Greedy consensus".)
  if (m.claims == nullptr) return;  // (never null)
  if (m.claims != claims_) {
    const std::strong_ordering order = claims_order(*m.claims, *claims_);  // mostly O(1)
    if (order > 0) return;
    if (order < 0) {
      claims_ = m.claims;
      bids_.clear();
      all_empty_ = false;
    } else if (std::less<>{}(m.claims.get(), claims_.get())) {
      claims_ = m.claims;  // equal lists made by two agents: hold one of them, as epochs
    }
  }
  for (const Bid& b : m.bids) {
    if (bids_.size() == epoch_->members.size()) break;  // nothing left to learn
    if (is_member(b.agent)) bids_.emplace(b.agent, b);
  }
}

void ProtocolAgent::receive_plans(const AgentMessage& m) {
  if (decided_) return;
  const auto index = static_cast<std::size_t>(m.member_index);
  if (self_index_ >= 0 && self_index_ < proposers() && m.member_index >= 0 &&
      index < state_known_.size() && !state_known_[index] && epoch_->members[index] == m.sender) {
    states_[index] = m.start;
    state_known_[index] = true;
    ++states_known_;
  }
  if (m.best == nullptr) return;
  if (m.best != best_) {
    if (!same_epoch(m.best->epoch, epoch_)) return;
    if (best_ == nullptr || proposal_before(*m.best, *best_)) best_ = m.best;
  }
  seen_ |= m.proposals_seen;  // best_ is now the least of both sets
}

void ProtocolAgent::update_plans() {
  if (decided_ || epoch_->tasks.empty()) return;
  const int count = proposers();
  const std::uint64_t own = self_index_ >= 0 && self_index_ < count ? 1ull << self_index_ : 0;
  // A proposal is of every task of the epoch: a proposer that lacks a definition (an
  // agent that adopted the epoch of one that read a newer Task_State) waits for it. A
  // proposal that left such tasks out would have the least makespan and win, and the
  // epoch, whose tasks do not change, would never plan them. Nor does a proposer
  // propose in an epoch whose tasks are not the open tasks it was last given (it
  // adopted the epoch of one that has not heard what it has, e.g. that a task is being
  // flown): a plan decided in it could give a task flown already to another agent.
  // (update() has left such an epoch before it gets here: the check states the rule.)
  if (own != 0 && (seen_ & own) == 0 && states_known_ == epoch_->members.size() &&
      (!view_ || *view_ == epoch_->tasks) && knows_every_task()) {
    auto mine = std::make_shared<const Proposal>(
        propose(epoch_, states_, tasks_, model_, self_index_, options_.exact, options_.search));
    if (best_ == nullptr || proposal_before(*mine, *best_)) best_ = std::move(mine);
    seen_ |= own;
  }
  const std::uint64_t all = count >= 64 ? ~0ull : (1ull << count) - 1;
  decided_ = best_ != nullptr && (seen_ & all) == all;
}

bool ProtocolAgent::knows_every_task() const {
  return std::all_of(epoch_->tasks.begin(), epoch_->tasks.end(),
                     [&](const std::string& t) { return tasks_.contains(t); });
}

double ProtocolAgent::timeout_seconds(const Heard& heard) const {
  return options_.timeout_factor * heard.seconds + options_.timeout_margin_seconds;
}

bool ProtocolAgent::timed_out(const Heard& heard, double now) const {
  return now - heard.last > timeout_seconds(heard);
}

double ProtocolAgent::last_heard(std::size_t index) const {
  const double direct = member_heard_[index].last;
  return relayed_.empty() ? direct : std::max(direct, relayed_[index]);
}

bool ProtocolAgent::lacked(std::size_t index) const {
  const std::size_t w = index / 64;
  const std::uint64_t bit = 1ull << (index % 64);
  return any_lacking_ && w < lacking_.size() && ((lacking_[w] | lacking_before_[w]) & bit) != 0;
}

// The lacks of the epoch being left, by id (adopt() gives them to the next epoch's bits):
// an epoch change must not stop a relay for a window, since at a peer that cannot hear a
// member, epochs that follow each other faster than its timeout would time it out.
void ProtocolAgent::carry_lacks() {
  if (!any_lacking_) return;
  for (std::size_t w = 0; w < lacking_.size(); ++w) {
    for (std::uint64_t bits = lacking_[w] | lacking_before_[w]; bits != 0; bits &= bits - 1) {
      const auto bit = static_cast<std::size_t>(std::countr_zero(bits));
      const std::size_t i = w * 64 + bit;
      if (i >= epoch_->members.size()) break;
      bool& current = carried_lacks_[epoch_->members[i]];
      current = current || ((lacking_[w] >> bit) & 1) != 0;
    }
  }
}

// A newer epoch that only removes members of this agent's epoch (a timeout at its maker),
// one of them a member this agent hears directly: its maker does not hear that member, so
// this agent relays it in the epochs that name it again. Without this, a peer that had
// once timed the member out (it cannot hear it, and no relay reached it within its
// timeout) would drop it again at once from every epoch that names it, before it sent a
// message there to say that it lacks it: the member's epochs and the peer's would follow
// each other for good. (An epoch that also adds a member is a join, which says nothing
// of what its maker hears: relaying then would only cost messages.)
void ProtocolAgent::note_left_out(const Epoch& newer, double now) {
  if (newer.members.size() >= epoch_->members.size()) return;
  // Both member lists are sorted: one merge pass, O(N) as adopt() is.
  std::vector<std::size_t> left_out;
  auto other = newer.members.begin();
  for (std::size_t i = 0; i < epoch_->members.size(); ++i) {
    const std::string& member = epoch_->members[i];
    if (other != newer.members.end() && *other < member) return;  // newer adds a member
    if (other != newer.members.end() && *other == member) {
      ++other;
      continue;
    }
    if (static_cast<int>(i) == self_index_ || i >= member_heard_.size()) continue;
    const Heard& h = member_heard_[i];
    if (now - h.last <= 0.5 * timeout_seconds(h)) left_out.push_back(i);  // heard lately
  }
  if (other != newer.members.end()) return;  // newer adds a member after the last of ours
  for (const std::size_t i : left_out) carried_lacks_[epoch_->members[i]] = true;
}

// One-way links. A member that stops hearing another directly keeps it while a member
// it hears relays it; the relays carry how long ago the relayer heard it (not a time,
// since clocks differ, and one hop only, so an age never grows by going round). So a
// member that some member cannot hear stays in the epoch for as long as a third hears
// both, and a dead one times out as it would (one latency later at most). On a fleet
// where every member hears every other, a round costs one O(N) pass here and nothing
// per message.
bool ProtocolAgent::scan_members(double now) {
  lacks_.clear();
  bool timed_out_any = false;
  const std::size_t n = member_heard_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<int>(i) == self_index_) continue;
    const Heard& h = member_heard_[i];
    const double timeout = timeout_seconds(h);
    if (now - h.last <= 0.5 * timeout) continue;  // heard directly lately: the common case
    timed_out_any = timed_out_any || now - last_heard(i) > timeout;
    if (lacks_.empty()) lacks_.assign((n + 63) / 64, 0);
    lacks_[i / 64] |= 1ull << (i % 64);
  }
  if (self_index_ < 0) lacks_.clear();
  return timed_out_any;
}

void ProtocolAgent::refresh_relays(double now) {
  links_.reset();
  if (self_index_ < 0) return;
  std::vector<Relay> relays;
  // A lacking bit is relayed for one to two windows after it was last told.
  if (now - link_window_start_ >= 0.5 * options_.timeout_margin_seconds) {
    lacking_before_.swap(lacking_);
    std::fill(lacking_.begin(), lacking_.end(), 0);
    any_lacking_ = std::any_of(lacking_before_.begin(), lacking_before_.end(),
                               [](std::uint64_t w) { return w != 0; });
    link_window_start_ = now;
    std::erase_if(carried_lacks_, [](const auto& lack) { return !lack.second; });
    for (auto& lack : carried_lacks_) lack.second = false;
  }
  if (!any_lacking_) {
    if (!lacks_.empty()) links_ = std::make_shared<const Links>(Links{lacks_, {}});
    return;
  }
  for (std::size_t w = 0; w < lacking_.size(); ++w) {
    std::uint64_t bits = lacking_[w] | lacking_before_[w];
    if (!lacks_.empty()) bits &= ~lacks_[w];
    for (; bits != 0; bits &= bits - 1) {
      const std::size_t i = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
      if (static_cast<int>(i) == self_index_) continue;
      Relay r;
      r.member_index = static_cast<int>(i);
      r.age_seconds = std::max(0.0, now - member_heard_[i].last);
      r.current_task_seconds = member_heard_[i].seconds;
      if (const auto it = relay_starts_.find(i); it != relay_starts_.end()) {
        r.has_start = true;
        r.start = it->second;
      }
      relays.push_back(r);
    }
  }
  if (!lacks_.empty() || !relays.empty()) {
    links_ = std::make_shared<const Links>(Links{lacks_, std::move(relays)});
  }
}

// A message of this agent's epoch from one of its members: whom the sender does not hear
// that this agent does, and what it relays.
void ProtocolAgent::receive_links(const AgentMessage& m, double now) {
  const std::size_t n = epoch_->members.size();
  const auto sender = static_cast<std::size_t>(m.member_index);
  if (self_index_ < 0 || m.member_index < 0 || sender >= n || epoch_->members[sender] != m.sender) {
    return;
  }
  static const Links kNone;
  const Links& links = m.links != nullptr ? *m.links : kNone;
  if (links.lacks.size() == lacking_.size()) {
    for (std::size_t w = 0; w < lacking_.size(); ++w) {
      const std::uint64_t own = w == static_cast<std::size_t>(self_index_) / 64
                                    ? 1ull << (self_index_ % 64)
                                    : 0;
      const std::uint64_t bits = links.lacks[w] & ~own & (lacks_.empty() ? ~0ull : ~lacks_[w]);
      lacking_[w] |= bits;
      any_lacking_ = any_lacking_ || bits != 0;
    }
  }
  if (options_.allocator == AllocatorKind::Improved && lacked(sender)) {
    relay_starts_[sender] = m.start;
  }
  const bool proposer = self_index_ < proposers() && !decided_;
  for (const Relay& r : links.relays) {
    if (!relay_fits(r, n, m.member_index) || r.member_index == self_index_) continue;
    const auto i = static_cast<std::size_t>(r.member_index);
    if (const double last = now - r.age_seconds; last > last_heard(i)) {
      if (relayed_.empty()) relayed_.assign(n, kNever);
      relayed_[i] = last;
      member_heard_[i].seconds = r.current_task_seconds;
    }
    if (proposer && r.has_start && i < state_known_.size() && !state_known_[i]) {
      states_[i] = r.start;
      state_known_[i] = true;
      ++states_known_;
    }
  }
}

void ProtocolAgent::update(double now) {
  // An epoch whose tasks are not the open tasks this agent was last given (adopted from
  // an agent that has not read what this one has) is left here for one of its own open
  // tasks, as set_tasks would: the agent neither bids nor proposes in it, and it must
  // not wait for a driver that calls set_tasks only when the open tasks change. Without
  // this a fleet could stall for good: if the agent that started such an epoch fails
  // before it reads the new tasks, the others' epoch without it keeps its tasks, and no
  // member bids or proposes there (tests/sim_ccs/protocol_agent_views_test.cpp).
  // (An epoch a new agent adopted that names it is left here too: receive.)
  if (renew_ || (view_ && *view_ != epoch_->tasks)) {
    renew_ = false;
    adopt(std::make_shared<const Epoch>(
              Epoch{epoch_->number + 1, epoch_->members, view_ ? *view_ : epoch_->tasks}),
          now);
  }
  // Membership: rebuilt only when a member timed out or someone joins (an O(N) scan of
  // numbers otherwise, which also finds the members not heard directly lately).
  bool changed = scan_members(now) || self_index_ < 0;
  for (auto j = joiners_.begin(); j != joiners_.end() && !changed; ++j) {
    const auto h = heard_.find(*j);
    changed = h != heard_.end() && !timed_out(h->second, now);
  }
  if (changed) {
    std::vector<std::string> view;
    for (std::size_t i = 0; i < epoch_->members.size(); ++i) {
      const bool alive = now - last_heard(i) <= timeout_seconds(member_heard_[i]);
      if (static_cast<int>(i) == self_index_ || alive) {
        view.push_back(epoch_->members[i]);
      }
    }
    for (const std::string& j : joiners_) {
      const auto h = heard_.find(j);
      if (h != heard_.end() && !timed_out(h->second, now)) view.push_back(j);
    }
    if (self_index_ < 0) view.push_back(self_.id);
    std::sort(view.begin(), view.end());
    view.erase(std::unique(view.begin(), view.end()), view.end());
    if (view != epoch_->members) {
      adopt(std::make_shared<const Epoch>(Epoch{epoch_->number + 1, std::move(view), epoch_->tasks}),
            now);
    }
  }
  refresh_relays(now);
  if (options_.allocator == AllocatorKind::Improved) {
    update_plans();
    return;
  }

  while (!complete()) {
    if (!bids_.contains(self_.id)) {
      if (!may_bid(now)) break;
      bids_.emplace(self_.id, own_bid());
    }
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
    const std::vector<Claim>& agreed = claims_->claims;
    const int step = static_cast<int>(std::count_if(
        agreed.begin(), agreed.end(), [&](const Claim& c) { return c.agent == winner->agent; }));
    // A new object (claims_ may be shared) that names the one it extends.
    auto next = std::make_shared<ClaimList>(ClaimList{agreed, true, claims_});
    next->claims.push_back(Claim{winner->task, winner->agent, winner->bid, step});
    claims_ = std::move(next);
    bids_.clear();
  }
}

std::vector<std::string> ProtocolAgent::unclaimed_tasks() const {
  std::set<std::string> claimed;
  for (const Claim& c : claims_->claims) claimed.insert(c.task);
  std::vector<std::string> open;
  for (const std::string& t : epoch_->tasks) {
    if (!claimed.contains(t)) open.push_back(t);
  }
  return open;
}

std::vector<std::string> ProtocolAgent::open_tasks() const {
  std::vector<std::string> open = unclaimed_tasks();
  std::erase_if(open, [&](const std::string& t) { return !tasks_.contains(t); });
  return open;
}

bool ProtocolAgent::plan_closed() const {
  if (epoch_started_ && epoch_started_->closed) return true;
  return std::any_of(claims_->claims.begin(), claims_->claims.end(), [&](const Claim& c) {
    const auto it = c.agent == self_.id ? tasks_.find(c.task) : tasks_.end();
    return it != tasks_.end() && never_ends(it->second.kind);
  });
}

bool ProtocolAgent::may_bid(double now) {
  // A bid over the tasks this agent can cost is not its bid over the stage's open tasks
  // when it lacks a definition (it adopted the epoch of an agent that read a newer
  // Task_State): it could win a task that the greedy gives another agent once this one
  // has taken the task it has not read. So it waits for the definitions, as long as a
  // silent member is waited for (then it bids on what it knows, so that a definition
  // that never comes does not stall the epoch). A closed plan bids nothing anyway.
  // (Its own claims too: a restarted process may adopt claims of its former self.)
  //
  // Nor does it bid in an epoch whose tasks are not the open tasks it was last given (it
  // adopted the epoch of one that has not heard what it has, e.g. that a task is being
  // flown), as a plan consensus proposer does not propose there: every stage needs every
  // member's bid, so none is decided in such an epoch, where the one that has not heard
  // could win the task flown already; update() leaves such an epoch for one of its own
  // open tasks. Not even an empty bid of a closed plan, which would complete a stage's
  // bids as well.
  if (view_ && *view_ != epoch_->tasks) return false;
  const auto known = [&](const std::string& t) { return tasks_.contains(t); };
  const std::vector<std::string> open = unclaimed_tasks();
  const std::vector<Claim>& claims = claims_->claims;
  const bool knows = std::all_of(open.begin(), open.end(), known) &&
                     std::all_of(claims.begin(), claims.end(), [&](const Claim& c) {
                       return c.agent != self_.id || known(c.task);
                     });
  if (knows || plan_closed()) return true;
  if (!lacking_since_) lacking_since_ = now;
  return timed_out(Heard{*lacking_since_, current_task_seconds()}, now);
}

Bid ProtocolAgent::own_bid() const {
  if (plan_closed()) return Bid{self_.id, {}, 0};
  // The agent's plan so far, costed exactly as greedy_allocate costs it.
  sim::Pose end = epoch_pose_;
  double time = 0;
  if (epoch_started_) {
    end = epoch_started_->end;
    time = epoch_started_->busy_seconds;
  }
  for (const Claim& c : claims_->claims) {
    if (c.agent != self_.id) continue;
    const auto task = tasks_.find(c.task);
    if (task == tasks_.end()) return Bid{self_.id, {}, 0};  // its plan cannot be costed
    const StepCost s = model_.append(self_, end, task->second);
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
  if (options_.allocator == AllocatorKind::Improved) return decided_ || epoch_->tasks.empty();
  // Not open_tasks(): tasks this agent has no definition of are still to allocate.
  return all_empty_ || claims_->claims.size() >= epoch_->tasks.size() || unclaimed_tasks().empty();
}

AgentMessage ProtocolAgent::message(double now) const {
  AgentMessage m;
  m.sender = self_.id;
  m.send_time = now;
  m.epoch = epoch_;
  m.member_index = self_index_;
  m.claims = claims_;
  if (options_.allocator == AllocatorKind::Improved) {
    m.start = own_start();
    m.best = best_;
    m.proposals_seen = seen_;
  } else {
    for (const auto& [agent, bid] : bids_) m.bids.push_back(bid);
  }
  m.links = links_;
  m.pose = self_.pose;
  m.current_task_seconds = current_task_seconds();
  return m;
}

double ProtocolAgent::current_task_seconds() const {
  // The expected time to finish the first step: the started one, if any.
  if (epoch_started_) return epoch_started_->busy_seconds;
  for (const Claim& c : claims()) {
    if (c.agent == self_.id) return c.bid;
  }
  return 0;
}

}  // namespace csl::ccs
