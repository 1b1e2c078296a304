#pragma once
// The messages of the distributed CCS protocol (docs/CCS.md, "Distributed protocol").
// Every agent broadcasts one AgentMessage per round: the Task_State part (the epoch's
// tasks and the claims agreed so far, with bids) and the Resource_State part (the
// sender's heartbeat: pose and how long its current task should still take).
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
};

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

struct AgentMessage {
  std::string sender;
  double send_time = 0;  // seconds
  SharedEpoch epoch;     // never null
  std::vector<Claim> claims;  // the agreed stages 0 .. claims.size()-1
  std::vector<Bid> bids;      // bids the sender knows for stage claims.size() (relayed)
  // Resource_State part.
  sim::Pose pose;
  double current_task_seconds = 0;  // expected time to finish its first step; 0: idle
};

}  // namespace csl::ccs
