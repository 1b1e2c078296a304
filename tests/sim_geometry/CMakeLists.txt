csl_test(csl_sim_geometry_tests
  SOURCES pose_test.cpp local_frame_test.cpp dubins_test.cpp dubins_reference.cpp
          dubins_point_test.cpp sweep_lanes_test.cpp task_cost_test.cpp angle_pairs_test.cpp
  DEPS csl_sim_geometry PkgConfig::SLEEF rapidcheck rapidcheck_gtest)
