# csl_msgs/msg/Primitive: a task's TRAVEL/TRACK primitive.
string behavior     # "TRAVEL" or "TRACK"
int32 dimension     # 0 point, 1 line, 2 area
string reference
bool has_radius
float64 radius      # loiter radius, metres
bool has_width
float64 width       # sweep lane spacing, metres
Point[] points
