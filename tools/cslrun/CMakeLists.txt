# cslrun: a thin main over csl_cslrun (the command line, as a library for tests and for
# CCS plugins such as the simulated fleet).
csl_library(csl_cslrun
  SOURCES cslrun_app.cpp test_ccs_plugin.cpp
  PUBLIC_DEPS csl_runtime_engine
  PRIVATE_DEPS csl_analysis csl_frontend CLI11::CLI11 fmt::fmt)
add_executable(cslrun main.cpp)
target_link_libraries(cslrun PRIVATE csl_cslrun csl_sim_runner)
csl_target_warnings(cslrun)
