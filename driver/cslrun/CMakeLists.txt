# csl_driver_cslrun: the cslrun command line (the engine, the pre-patch check as its patch
# reviewer) and its CCS plugins: --test-ccs (runtime/engine/test_ccs.h) and --sim (the
# simulated fleet, sim/runner), --dds (vehicle processes over DDS, dds/).
csl_library(csl_driver_cslrun
  SOURCES cslrun.cpp serve.cpp test_ccs_plugin.cpp sim_plugin.cpp dds_plugin.cpp
  PUBLIC_DEPS csl_driver csl_runtime_engine csl_server
  PRIVATE_DEPS csl_analysis csl_dds csl_sim_runner csl_sim_fleet csl_frontend CLI11::CLI11 fmt::fmt)
