# csl_msgs/msg/Claim: stage k of an epoch's allocation (docs/CCS.md).
string task
string agent
float64 bid         # completion time, seconds
int32 step
