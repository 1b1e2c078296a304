# csl_driver_cslexp: the cslexp command line (table2, quality) over csl_experiment.
csl_library(csl_driver_cslexp
  SOURCES cslexp.cpp
  PUBLIC_DEPS csl_driver
  PRIVATE_DEPS csl_experiment CLI11::CLI11)
