# csl_msgs/msg/TaskState on rt/csl/task_state: the engine's whole Task_State.
# QoS: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1, durability_service KEEP_LAST 1.
string agent_id     # "publisher"
float64 send_time   # the engine's cycle time, seconds
TaskRecord[] tasks
