csl_test(csl_sim_geometry_tests
  SOURCES pose_test.cpp local_frame_test.cpp dubins_test.cpp dubins_reference.cpp
          dubins_point_test.cpp sweep_lanes_test.cpp task_cost_test.cpp angle_pairs_test.cpp
  DEPS csl_sim_geometry PkgConfig::SLEEF rapidcheck rapidcheck_gtest)

# The lattice of exact tangencies (dubins_lattice_test.cpp), twice: against the library as
# built, and with the Dubins kernels compiled into the test at -O3 -march=native, whose
# FMA contraction rounds the tangencies differently. Both must agree with the reference.
csl_test(csl_sim_dubins_lattice_tests SOURCES dubins_lattice_test.cpp DEPS csl_sim_geometry)
csl_test(csl_sim_dubins_lattice_native_tests
  SOURCES dubins_lattice_test.cpp
          ${PROJECT_SOURCE_DIR}/sim/geometry/pose.cpp ${PROJECT_SOURCE_DIR}/sim/geometry/dubins_words.cpp
          ${PROJECT_SOURCE_DIR}/sim/geometry/dubins.cpp ${PROJECT_SOURCE_DIR}/sim/geometry/dubins_length.cpp
          ${PROJECT_SOURCE_DIR}/sim/geometry/dubins_point.cpp
  DEPS Eigen3::Eigen PkgConfig::SLEEF
  NO_PCH)
target_include_directories(csl_sim_dubins_lattice_native_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(csl_sim_dubins_lattice_native_tests PRIVATE
  -O3 -march=native -fno-trapping-math -fno-math-errno)
