# csl_sim_geometry: poses, the local frame (GeographicLib), Dubins paths, and what
# each primitive costs and how it is flown (shared by the CCS and the fleet).
csl_library(csl_sim_geometry
  SOURCES pose.cpp local_frame.cpp dubins_words.cpp dubins.cpp dubins_length.cpp dubins_point.cpp
          sweep_lanes.cpp route.cpp task_geometry.cpp primitive_geometry.cpp
  PUBLIC_DEPS csl_ir Eigen3::Eigen
  PRIVATE_DEPS ${GeographicLib_LIBRARIES} PkgConfig::SLEEF)
target_include_directories(csl_sim_geometry SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
# The two Dubins kernels: sqrt as one instruction (no errno check and its branch) and
# comparisons free to be if-converted (no FP traps). Measured 3-7 % faster
# (docs/PERFORMANCE.md); the project uses neither errno from maths nor FP exceptions.
set_source_files_properties(dubins_length.cpp dubins_point.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
