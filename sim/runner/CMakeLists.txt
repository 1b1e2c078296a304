# csl_sim_runner: what `cslrun --sim` runs (docs/SIMULATOR.md): the simulated fleet as the
# engine's CCS port, the centralised and distributed allocators it drives, timed patches,
# the default fleet, the --until done predicate, the run summary and its KML. The cslrun
# plugin that wires it is command-line code: driver/cslrun/sim_plugin.h.
csl_library(csl_sim_runner
  SOURCES sim_inputs.cpp centralised_allocator.cpp distributed_allocator.cpp
          stop_predicate.cpp fleet_port.cpp summary.cpp default_fleet.cpp
          fleet_timing.cpp
  PUBLIC_DEPS csl_analysis csl_sim_fleet csl_sim_ccs csl_runtime_engine csl_runtime_core
  PRIVATE_DEPS csl_frontend fmt::fmt)
