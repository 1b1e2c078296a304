# csl_msgs/msg/StartState: plan consensus (docs/CCS.md): where a member's plans start in
# its epoch. Poses are geographic (every vehicle has its own local frame).
float64 lat
float64 lon
float64 yaw             # degrees clockwise from north
float64 speed           # m/s
float64 turn_radius     # metres
bool started            # it flies a step of its own (not in the epoch's tasks)
float64 started_end_lat
float64 started_end_lon
float64 started_end_yaw
float64 busy_seconds    # the started step's remaining time
bool closed             # the started step is a track task: it takes nothing more
