# csl_msgs/msg/AgentMessage on rt/csl/ccs/agent_message: a vehicle's protocol message of
# one round. QoS: BEST_EFFORT, VOLATILE, KEEP_LAST 1 per sender (@key).
string sender
float64 send_time
int32 epoch_number
string[] epoch_members
string[] epoch_tasks
Claim[] claims
Bid[] bids
float64 lat
float64 lon
float64 yaw
float64 current_task_seconds
string flying       # the task it flies; empty: none
string[] done       # done by it, not yet done in the Task_State
# Plan consensus (empty in the greedy consensus but member_index):
int32 member_index      # the sender's index in epoch_members; -1: none
StartState start
Proposal[<=1] best      # the best proposal it knows; empty: none
uint64 proposals_seen   # the proposers that proposal covers (bit k: rank k)
# Both protocols (docs/CCS.md, "Network and membership"):
uint64[] lacks          # members not heard directly lately (bit i of word i / 64); empty: none
Relay[] relays          # what it relays for members some member it hears does not hear
# Which process sent it (docs/DDS.md, "One process per vehicle id"):
int64 incarnation_start     # when it started: wall clock, ns since 1970
uint64 incarnation_random   # a random number drawn when it started
