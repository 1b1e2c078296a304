# csl_sim_runner: `cslrun --sim` (docs/SIMULATOR.md): the simulated fleet as the engine's
# CCS port, the centralised and distributed allocators it drives, timed patches, the
# --until done predicate, the run summary and its KML, and the cslrun plugin.
csl_library(csl_sim_runner
  SOURCES sim_inputs.cpp centralised_allocator.cpp distributed_allocator.cpp
          stop_predicate.cpp fleet_port.cpp summary.cpp sim_plugin.cpp
          fleet_timing.cpp
  PUBLIC_DEPS csl_analysis csl_sim_fleet csl_sim_ccs csl_runtime_engine csl_runtime_core csl_cslrun
  PRIVATE_DEPS csl_frontend CLI11::CLI11 fmt::fmt)
