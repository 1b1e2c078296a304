# csl_msgs/msg/Signal on rt/csl/signal: one change of an external signal, e.g. raised by
# a vehicle's detector (docs/SEMANTICS.md section 10, docs/DDS.md "Signals").
# QoS: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per name (@key), durability_service
# KEEP_LAST 1.
string name         # a signal name: [A-Za-z_][A-Za-z0-9_]*, at most 256 bytes
bool value          # true: set; false: cleared
bool has_point      # false: the signal keeps the point it had (lat, lon not read)
float64 lat         # degrees, [-90, 90], finite
float64 lon         # degrees, [-180, 180], finite
string source       # who raised it; empty or at most 64 of [A-Za-z0-9_.-]; journaled as dds:SOURCE
float64 send_time   # the sender's clock, seconds (informative)
