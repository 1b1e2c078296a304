# csl_msgs/msg/Relay (dds/csl_msgs.idl Relay_): what a vehicle relays for a member of
# its epoch that a member it hears does not hear itself (docs/CCS.md, "Network and
# membership": a one-way link).
int32 member_index          # in the epoch's members
float64 age_seconds         # since the relayer last heard it directly, >= 0
float64 current_task_seconds
StartState[<=1] start       # its start state in the epoch (plan consensus); empty: not known
string flying               # the task it flies; empty: none
string[] done               # the tasks it has done that the engine has not published as done
