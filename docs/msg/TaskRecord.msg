# csl_msgs/msg/TaskRecord: one TASK of the paper's Task_State.
string id
string mission
float64 creation_time
string status       # "todo" "assigned" "done" "cancelled"
float64 status_time
string agent_id     # empty: none
int32 step          # -1: none
float64 cost        # metres
Primitive[<=1] definition  # empty for terminal tasks
