# csl_sim_geometry: poses, the local frame (GeographicLib), Dubins paths, and what
# each primitive costs and how it is flown (shared by the CCS and the fleet).
csl_library(csl_sim_geometry
  SOURCES pose.cpp local_frame.cpp dubins_words.cpp dubins.cpp dubins_length.cpp dubins_point.cpp
          sweep_lanes.cpp route.cpp task_geometry.cpp primitive_geometry.cpp
  PUBLIC_DEPS csl_ir Eigen3::Eigen
  PRIVATE_DEPS ${GeographicLib_LIBRARIES})
target_include_directories(csl_sim_geometry SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
