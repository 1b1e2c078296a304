# cslexp: the paper's experiment (docs/EXPERIMENTS.md), a main over csl_driver_cslexp.
add_executable(cslexp main.cpp)
target_link_libraries(cslexp PRIVATE csl_driver_cslexp)
csl_target_warnings(cslexp)
add_dependencies(cslexp cslfleet)  # table2 --transport dds starts the cslfleet beside it
