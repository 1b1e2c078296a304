# csl_sim_fleet: simulated vehicles (kinematics, guidance), the six primitives flown,
# the fleet container, and the KML writer for Google Earth.
csl_library(csl_sim_fleet
  SOURCES kinematics.cpp planned_path.cpp guidance.cpp task_executor.cpp vehicle.cpp
          fleet.cpp kml.cpp targets.cpp
  PUBLIC_DEPS csl_sim_geometry csl_ir
  PRIVATE_DEPS fmt::fmt)
