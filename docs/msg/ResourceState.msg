# csl_msgs/msg/ResourceState on rt/csl/resource_state: one vehicle's own RESOURCE.
# QoS: BEST_EFFORT, VOLATILE, KEEP_LAST 1 per agent_id (the IDL's @key; ROS 2 .msg
# files have no keys).
string agent_id
float64 send_time
ResourceRecord[] resources
