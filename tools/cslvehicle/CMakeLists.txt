# cslvehicle: the main over csl_driver_cslvehicle.
add_executable(cslvehicle main.cpp)
target_link_libraries(cslvehicle PRIVATE csl_driver_cslvehicle)
csl_target_warnings(cslvehicle)
