# cslrun: the main over csl_driver_cslrun (signal handlers, the list of CCS plugins).
add_executable(cslrun main.cpp)
target_link_libraries(cslrun PRIVATE csl_driver_cslrun)
csl_target_warnings(cslrun)
