#pragma once
// The messages of the distributed CCS protocol (docs/CCS.md, "Distributed protocol").
// Every agent broadcasts one AgentMessage per round: the Task_State part (the epoch's
// tasks and the claims agreed so far, with bids) and the Resource_State part (the
// sender's heartbeat: pose and how long its current task should still take).
#include <algorithm>
#include <cmath>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/geometry/pose.h"

namespace csl::ccs {

// An allocation epoch: who takes part and which tasks are allocated. Every change of
// members or tasks starts a new epoch, whose allocation starts from empty plans (tasks
// of an agent that left are back to todo and are allocated again). Epochs are ordered by
// (number, members, tasks); the greater one wins when two agents disagree.
struct Epoch {
  int number = 0;
  std::vector<std::string> members;  // agent ids, sorted
  std::vector<std::string> tasks;    // task ids, sorted
  friend bool operator==(const Epoch&, const Epoch&) = default;
  friend auto operator<=>(const Epoch&, const Epoch&) = default;
};

// Stage k of an epoch's allocation: task `task` appended to the plan of `agent`, whose
// completion time with it is `bid` seconds. Claims are agreed in order (the greedy's
// steps); step = the task's index in that agent's plan.
struct Claim {
  std::string task;
  std::string agent;
  double bid = 0;
  int step = 0;
  friend bool operator==(const Claim&, const Claim&) = default;
};

// A total order on claims: by step, task, agent, then bid (exactly; bids are finite, so
// two claims are equal in it exactly when they are ==).
inline std::strong_ordering claim_order(const Claim& a, const Claim& b) {
  if (a.step != b.step) return a.step <=> b.step;
  if (const auto c = a.task <=> b.task; c != 0) return c;
  if (const auto c = a.agent <=> b.agent; c != 0) return c;
  if (a.bid < b.bid) return std::strong_ordering::less;
  if (b.bid < a.bid) return std::strong_ordering::greater;
  return std::strong_ordering::equal;
}

// Greedy consensus: which of two claim lists of one epoch wins (less: `a`) when two agents
// hold different ones: the longer, then, at one length, the first claim by claim, in
// claim_order. Equal only when the lists are equal (docs/CCS.md, "Greedy consensus").
inline std::strong_ordering claims_order(const std::vector<Claim>& a, const std::vector<Claim>& b) {
  if (a.size() != b.size()) return b.size() <=> a.size();
  return std::lexicographical_compare_three_way(a.begin(), a.end(), b.begin(), b.end(),
                                                claim_order);
}

// A greedy consensus claim list, shared as an epoch is: a message holds its sender's
// object, and agents whose lists are equal end up holding one (the one at the lower
// address), so that comparing a message's list with an agent's is mostly comparing two
// pointers, and otherwise mostly comparing two claims: a list an agent made by deciding a
// stage names the list it extended, and two lists that extend one object differ at most
// in their last claims (docs/CCS.md, "Scale"). The prefix is a weak pointer: a list does
// not keep the lists before it alive, and an expired one still names its object (its
// control block lives while it is named, so no other list can take its place).
struct ClaimList {
  std::vector<Claim> claims;
  bool extends = false;                    // claims = prefix's claims + one claim
  std::weak_ptr<const ClaimList> prefix;   // if extends
};
using SharedClaims = std::shared_ptr<const ClaimList>;

// claims_order of two lists.
inline std::strong_ordering claims_order(const ClaimList& a, const ClaimList& b) {
  if (a.claims.size() == b.claims.size() && a.extends && b.extends &&
      !a.prefix.owner_before(b.prefix) && !b.prefix.owner_before(a.prefix)) {
    return claim_order(a.claims.back(), b.claims.back());
  }
  return claims_order(a.claims, b.claims);
}

// An agent's bid for a stage: its least completion time over the open tasks and for
// which task; task empty = the agent cannot take more (no open task, or plan closed).
struct Bid {
  std::string agent;
  std::string task;
  double bid = 0;
};

// An epoch is shared, never copied: every member's state and every message of a round
// name the same members and tasks, and copying them per message and per recipient made
// the protocol's memory grow with the cube of the fleet (docs/CCS.md, "Scale").
using SharedEpoch = std::shared_ptr<const Epoch>;

// Equal epochs, by identity first (the common case: both hold the same object).
inline bool same_epoch(const SharedEpoch& a, const SharedEpoch& b) {
  return a == b || *a == *b;
}

// Where an agent's plans start in an epoch, as it broadcasts it (plan consensus, see
// protocol_agent.h): its pose when the epoch began, and the step it is flying (which is
// its own and not in the epoch's tasks) if any.
struct StartState {
  sim::Pose pose;
  double speed = 20;
  double turn_radius = 100;
  bool started = false;
  sim::Pose started_end;      // where the started step ends
  double busy_seconds = 0;    // its remaining time
  bool closed = false;        // the started step is a track task: it takes nothing more
};

// A complete allocation of an epoch, proposed by one of its proposers (plan consensus):
// every claim of every member, by agent then step, bid = the step's completion time.
struct Proposal {
  SharedEpoch epoch;
  int proposer = 0;        // rank among the epoch's proposers (the first members by id)
  double makespan = 0;     // seconds
  double total_cost = 0;   // metres
  std::vector<Claim> claims;
};
using SharedProposal = std::shared_ptr<const Proposal>;

// The order in which proposals win: least makespan, then least total cost (exactly, so
// every agent picks the same), then the lower proposer rank.
inline bool proposal_before(const Proposal& a, const Proposal& b) {
  if (a.makespan != b.makespan) return a.makespan < b.makespan;
  if (a.total_cost != b.total_cost) return a.total_cost < b.total_cost;
  return a.proposer < b.proposer;
}

// What a member relays for another member of their epoch that some member it hears
// does not hear itself (a one-way link: docs/CCS.md, "Network and membership"): that it
// heard it directly `age_seconds` ago, what it reported, and (plan consensus) its start
// state in the epoch once it has it. Relayed one hop only: a relay is of a member heard
// directly, so a dead member's relays stop when it stops being heard.
struct Relay {
  int member_index = 0;             // in the epoch's members
  double age_seconds = 0;           // since the relayer last heard it directly, >= 0
  double current_task_seconds = 0;  // as it last reported
  bool has_start = false;
  StartState start;
};

// Whether `relay`, sent by member `sender` of an epoch of `members` members, is of another
// member, with finite numbers >= 0 (what the decoder and the agent both take; a relay
// that does not fit is dropped).
inline bool relay_fits(const Relay& relay, std::size_t members, int sender) {
  return relay.member_index >= 0 && relay.member_index != sender &&
         static_cast<std::size_t>(relay.member_index) < members &&
         std::isfinite(relay.age_seconds) && relay.age_seconds >= 0 &&
         std::isfinite(relay.current_task_seconds) && relay.current_task_seconds >= 0;
}

// A member's one-way links (docs/CCS.md, "Network and membership"): the members it has
// not heard directly lately (bit i of word i / 64: member index i; empty: none) and its
// relays.
struct Links {
  std::vector<std::uint64_t> lacks;
  std::vector<Relay> relays;
};

// Its fields are in the order a receiver reads them: what every message is read for
// comes first, so that it spans few cache lines (a round of N agents reads N^2 messages).
struct AgentMessage {
  std::string sender;
  double send_time = 0;  // seconds
  SharedEpoch epoch;     // never null
  SharedClaims claims;    // never null: the agreed stages (greedy), claims->claims
  // The sender's index in the epoch's members (-1: not a member; both protocols).
  int member_index = -1;
  // Resource_State: the expected time to finish its first step (0: idle).
  double current_task_seconds = 0;
  // Both protocols, from a member: whom it lacks and what it relays; null (the common
  // case) when it hears every member directly and relays nothing.
  std::shared_ptr<const Links> links;
  std::vector<Bid> bids;  // bids the sender knows for the stage after them (relayed)
  // Plan consensus: its start state, the best proposal it knows and which proposers'
  // proposals that covers (bit k: proposer rank k).
  StartState start;
  SharedProposal best;
  std::uint64_t proposals_seen = 0;
  sim::Pose pose;  // Resource_State
};

}  // namespace csl::ccs
