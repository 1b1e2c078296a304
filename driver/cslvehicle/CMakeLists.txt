# csl_driver_cslvehicle: one vehicle process over DDS (dds/vehicle_node.h).
csl_library(csl_driver_cslvehicle
  SOURCES cslvehicle.cpp
  PUBLIC_DEPS csl_driver
  PRIVATE_DEPS csl_dds csl_sim_runner CLI11::CLI11 fmt::fmt)
