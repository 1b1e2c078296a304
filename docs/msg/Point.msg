# csl_msgs/msg/Point (csl_msgs::msg::dds_::Point_): a point of a primitive.
float64 lat
float64 lon
bool has_alt
float64 alt
