# csl_msgs/msg/Bid: an agent's bid for the next stage; task empty: it can take nothing.
string agent
string task
float64 bid
