# cslfleet: the main over csl_driver_cslfleet; it starts the cslvehicle built beside it.
add_executable(cslfleet main.cpp)
target_link_libraries(cslfleet PRIVATE csl_driver_cslfleet)
csl_target_warnings(cslfleet)
add_dependencies(cslfleet cslvehicle)
