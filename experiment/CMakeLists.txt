# csl_experiment: the paper's experiment (section V, Table II, Figures 13 and 14) rerun
# through the engine and the simulated fleet, and the allocation-quality study
# (docs/EXPERIMENTS.md). driver/cslexp is its command line.
csl_library(csl_experiment
  SOURCES stats.cpp workload.cpp quality.cpp engine_run.cpp report.cpp svg.cpp
          experiment.cpp
  PUBLIC_DEPS csl_sim_ccs csl_sim_geometry csl_sim_runner csl_runtime_engine csl_analysis
  PRIVATE_DEPS fmt::fmt)
