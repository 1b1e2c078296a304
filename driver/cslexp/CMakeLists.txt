# csl_driver_cslexp: the cslexp command line (table2, quality) over csl_experiment.
csl_library(csl_driver_cslexp
  SOURCES cslexp.cpp dds_fleet.cpp
  PUBLIC_DEPS csl_driver csl_experiment csl_dds
  PRIVATE_DEPS csl_frontend_xml CLI11::CLI11 fmt::fmt)
