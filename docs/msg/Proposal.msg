# csl_msgs/msg/Proposal: plan consensus (docs/CCS.md): a complete allocation of the
# sender's epoch (the AgentMessage's) by one of its proposers.
int32 proposer          # rank among the epoch's proposers
float64 makespan        # seconds
float64 total_cost      # metres
Claim[] claims          # by agent then step; bid = the step's completion time
