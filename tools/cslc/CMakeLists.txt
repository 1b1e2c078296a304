add_executable(cslc main.cpp)
target_link_libraries(cslc PRIVATE csl_driver_cslc)
csl_target_warnings(cslc)
