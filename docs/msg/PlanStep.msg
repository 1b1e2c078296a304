# csl_msgs/msg/PlanStep: one task of a vehicle's agreed plan.
string task
int32 step
float64 cost        # metres
