add_executable(cslc main.cpp)
target_link_libraries(cslc PRIVATE csl_driver)
csl_target_warnings(cslc)
