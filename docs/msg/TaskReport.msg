# csl_msgs/msg/TaskReport on rt/csl/ccs/task_report: what a vehicle tells the engine.
# QoS: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per vehicle_id (@key), liveliness
# MANUAL_BY_TOPIC with the lease (default 1.5 s): the vehicle's heartbeat.
string vehicle_id
float64 send_time
int32 epoch_number
bool settled        # the plan is of a complete allocation
string flying       # empty: none
PlanStep[] plan
string[] done
# The writing process's incarnation, as in AgentMessage (informative):
int64 incarnation_start
uint64 incarnation_random
