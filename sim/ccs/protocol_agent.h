#pragma once
// One agent of the distributed CCS protocol (docs/CCS.md, "Distributed protocol"), in one
// of two modes (ProtocolOptions::allocator).
//
// Improved (the default): plan consensus. Every member broadcasts its start state (where
// its plans start in the epoch). Each of the epoch's proposers (its first `proposers`
// members by id), once it has heard the start state of every member, computes a complete
// allocation (plan_consensus.h: the improved allocator, its search seeded by the
// proposer's rank) and broadcasts it. Every agent keeps the best proposal it has heard
// (proposal_before: least makespan, then total cost, then rank) with the set of proposers
// that set covers, and relays both; once that set is every proposer, the agent has
// decided: the claims are the best proposal's. Every agent that decides picks the same
// proposal (the minimum over the same proposals), so the fleet agrees without a central
// planner, at the improved allocator's quality, within a few rounds (proposals are
// relayed; a start state is heard from its member, or relayed over a one-way link).
//
// Greedy (the paper's): a consensus on the centralised greedy's steps. For stage k of an epoch every member
// computes its own bid from the k agreed claims (its least completion time over the open
// tasks), broadcasts it, and relays the bids it heard; once an agent holds the bids of
// all members it decides stage k: the least bid wins, ties by agent id then task id.
// Every agent that decides stage k decides the same claim, since the bids are fixed
// functions of the agreed prefix; agents that lag adopt longer claim lists they receive.
// Bids are taken only from a sender whose claims are the agent's; of two lists of one
// length (which that induction rules out, but two processes under one id would make)
// the lesser in claims_order wins, so they meet.
// With no loss the claims are exactly greedy_allocate's steps (same cost model, poses).
// A member bids only once it has the definition of every open task (and of its own
// claims): one that adopted the epoch of an agent that read a newer Task_State first
// waits for it, up to a member's timeout (then bids on the tasks it knows), since a bid
// over fewer tasks could win a stage the greedy gives another agent. Nor does a member
// bid in an epoch whose tasks are not the open tasks it was last given (as a proposer
// does not propose there): no stage of it is decided.
//
// Membership: a member that has not been heard (directly, or through a member that
// relays it: a one-way link) for
//   timeout_factor * (its reported current_task_seconds) + timeout_margin_seconds
// has left; an agent heard that is not a member has joined. Either starts a new epoch
// (number + 1), whose allocation starts again with every task of the epoch open, so the
// tasks of an agent that left go back to todo and are re-allocated. A new agent (it has
// held no epoch with another member: a process that restarted within the timeout) that
// adopts an epoch naming it starts the next one too: its former self's bids, start state
// or proposal may still be held there, and its own now differ.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sim/ccs/cost_model.h"
#include "sim/ccs/plan_consensus.h"
#include "sim/ccs/problem.h"
#include "sim/ccs/protocol_messages.h"

namespace csl::ccs {

struct ProtocolOptions {
  double timeout_factor = 1.5;
  double timeout_margin_seconds = 5.0;
  AllocatorKind allocator = AllocatorKind::Improved;
  // Plan consensus: how many members (the first by id) propose, in [1, 64]; more search
  // more (their local searches are seeded differently) and compute more.
  int proposers = 3;
  ExactFitOptions exact;  // of each proposal
  // Of each proposal's local search: a bounded budget, since a proposer computes its
  // proposal within one round (about 0.1 s at 100 tasks x 10 vehicles; docs/CCS.md).
  LocalSearchOptions search = {.max_evaluations = 100'000};
};
inline constexpr int kMaxProposers = 64;

class ProtocolAgent {
 public:
  // `tasks` and `model` must outlive the agent. The agent starts in epoch `initial`
  // (a fresh joiner: number -1, members {self}).
  ProtocolAgent(Agent self, const TaskBook& tasks, const CostModel& model,
                ProtocolOptions options, Epoch initial, double now);
  // The same, starting in an epoch shared with other agents (not null).
  ProtocolAgent(Agent self, const TaskBook& tasks, const CostModel& model,
                ProtocolOptions options, SharedEpoch initial, double now);

  void set_pose(const sim::Pose& pose) { self_.pose = pose; }
  // The step the agent is flying, which stays its own (it is not in the epoch's tasks):
  // its bids start where that step ends, `busy_seconds` from now; `closed`: a track
  // task, after which it takes nothing. Taken, like the pose, when an epoch begins.
  // Without a call (or after clear_started) bids start at the pose, at time 0.
  void set_started(const sim::Pose& end, double busy_seconds, bool closed);
  void clear_started() { started_.reset(); }
  // The step it started is no longer its own, though it did not end (another vehicle
  // keeps it or has done it: docs/DDS.md, "Two vehicles on one task"). If the epoch's
  // start state holds it, a new epoch begins (number + 1, the same members and tasks),
  // whose plans start at the pose, now: the old one would plan this agent busy until
  // that step would have ended, where it would have ended. (clear_started, for a step
  // that ended, keeps the epoch: its start state was right.)
  void give_up_started(double now);
  // The open tasks changed (a new Task_State): a new epoch with these tasks. The agent
  // proposes (plan consensus) or bids (greedy) only in an epoch of the open tasks it was
  // last given (any epoch, before the first call), and update() leaves an epoch it
  // adopted of other tasks for one of these; so a call when they change is enough (a
  // call per round with the same tasks costs a comparison).
  void set_tasks(std::vector<std::string> open_tasks, double now);
  void receive(const AgentMessage& message, double now);
  // Membership and timeouts, own bid, decisions. Call once per round after receiving.
  void update(double now);
  [[nodiscard]] AgentMessage message(double now) const;

  [[nodiscard]] const std::string& id() const { return self_.id; }
  [[nodiscard]] const Epoch& epoch() const { return *epoch_; }
  [[nodiscard]] const SharedEpoch& shared_epoch() const { return epoch_; }
  // Greedy: the claims agreed so far. Improved: the decided proposal's (none before).
  [[nodiscard]] const std::vector<Claim>& claims() const {
    return decided_ ? best_->claims : claims_->claims;
  }
  // Greedy: every task of the epoch is claimed, or no member can take more. Improved:
  // decided (or the epoch has no task).
  [[nodiscard]] bool complete() const;
  // Improved: the proposal this agent decided on, if it has (shared by every agent and
  // message that holds it).
  [[nodiscard]] const Proposal* decided() const { return decided_ ? best_.get() : nullptr; }

 private:
  void adopt(SharedEpoch epoch, double now);
  void receive_plans(const AgentMessage& message);
  void update_plans();
  [[nodiscard]] StartState own_start() const;
  [[nodiscard]] int proposers() const;
  [[nodiscard]] bool is_member(const std::string& agent) const;
  [[nodiscard]] Bid own_bid() const;
  // Greedy: the epoch's tasks not claimed yet, and those of them this agent can cost.
  [[nodiscard]] std::vector<std::string> unclaimed_tasks() const;
  [[nodiscard]] std::vector<std::string> open_tasks() const;
  [[nodiscard]] bool plan_closed() const;  // greedy: it takes nothing more in the epoch
  // Greedy: whether it bids now (it knows every open task, or has waited long enough).
  [[nodiscard]] bool may_bid(double now);
  [[nodiscard]] bool knows_every_task() const;  // the definition of each of the epoch's tasks

  Agent self_;
  struct Started {
    sim::Pose end;
    double busy_seconds = 0;
    bool closed = false;
  };
  sim::Pose epoch_pose_;  // own pose when the epoch began: all its bids start here
  std::optional<Started> started_, epoch_started_;  // now, and when the epoch began
  const TaskBook& tasks_;
  const CostModel& model_;
  ProtocolOptions options_;
  SharedEpoch epoch_;
  std::optional<std::vector<std::string>> view_;  // the last set_tasks's, sorted
  // It has held no epoch with another member yet (a new process: started alone); renew_:
  // it adopted, so, an epoch that names it, and starts the next one in update().
  bool fresh_ = true;
  bool renew_ = false;
  SharedClaims claims_;              // never null
  std::map<std::string, Bid> bids_;  // for the stage after claims_
  bool all_empty_ = false;           // the last stage's bids were all empty
  std::optional<double> lacking_since_;  // it first lacked an open task's definition
  struct Heard {
    double last = 0;     // when its last message arrived
    double seconds = 0;  // the current_task_seconds it reported
  };
  // Members are looked up by their index in the epoch (messages carry it) so that a round
  // of N agents costs O(N^2) array accesses, not map look-ups; others by id.
  std::vector<Heard> member_heard_;    // by index in epoch_->members
  std::map<std::string, Heard> heard_;  // non-members, and members of earlier epochs
  std::set<std::string> joiners_;
  [[nodiscard]] bool timed_out(const Heard& heard, double now) const;
  [[nodiscard]] double timeout_seconds(const Heard& heard) const;
  // One-way links (docs/CCS.md, "Network and membership"): a member is heard directly
  // while its own last message is less than half its timeout old. lacks_: the members
  // this agent does not hear so (bit per member index; empty: none); lacking_: those
  // that a member told it it lacks, in this window and the one before (a window is half
  // the timeout margin); it relays those it hears (links_), with their start states
  // (plan consensus) once it has them.
  //
  // Whether a member (not itself) timed out; fills lacks_.
  bool scan_members(double now);
  [[nodiscard]] double last_heard(std::size_t index) const;  // directly or through a relay
  // By member index, when it was last heard through a relay (-infinity: never; empty:
  // none in this epoch). Kept out of Heard, which a round of N agents writes N^2 times.
  std::vector<double> relayed_;
  void refresh_relays(double now);
  void receive_links(const AgentMessage& message, double now);
  [[nodiscard]] bool lacked(std::size_t index) const;
  std::vector<std::uint64_t> lacks_, lacking_, lacking_before_;
  bool any_lacking_ = false;  // some bit of lacking_ or lacking_before_
  double link_window_start_ = 0;
  // The lacks kept across epochs (carried_lacks_, below).
  void carry_lacks();
  void note_left_out(const Epoch& newer, double now);
  std::map<std::size_t, StartState> relay_starts_;
  std::shared_ptr<const Links> links_;  // what its message says of them (null: nothing)
  [[nodiscard]] double current_task_seconds() const;  // as its heartbeat reports it
  // Plan consensus.
  int self_index_ = -1;                     // in epoch_->members
  std::vector<StartState> states_;          // by member index (proposers only)
  std::vector<bool> state_known_;
  std::size_t states_known_ = 0;
  SharedProposal best_;
  std::uint64_t seen_ = 0;                  // proposers whose proposals best_ covers
  bool decided_ = false;
  // Lacks by id, across epochs: those of the epoch it left, and the members a peer's newer
  // epoch left out though this agent hears them directly; true: told in this window.
  // adopt() turns those of the new epoch's members into bits (so an epoch change does not
  // stop the relays that keep a member alive at a peer that cannot hear it). Last, after
  // what every round reads.
  std::map<std::string, bool> carried_lacks_;
};

}  // namespace csl::ccs
