# csl_driver_cslfleet: starts and watches one cslvehicle process per vehicle of a fleet
# (cslfleet up), and publishes external signals over DDS (cslfleet signal).
csl_library(csl_driver_cslfleet
  SOURCES cslfleet.cpp signal_command.cpp
  PUBLIC_DEPS csl_driver
  PRIVATE_DEPS csl_dds csl_sim_runner CLI11::CLI11 fmt::fmt)
