# csl_msgs/msg/ResourceRecord: one RESOURCE of the paper's Resource_State.
string agent_id
string task_id      # empty: none
string status       # "idle" "assigned"
float64 status_time
float64 lat
float64 lon
float64 alt
float64 pitch
float64 roll
float64 yaw         # degrees clockwise from north
float64 velocity
float64 battery_level
string error_message
