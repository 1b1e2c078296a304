csl_test(csl_sim_fleet_tests
  SOURCES kinematics_test.cpp planned_path_test.cpp executor_test.cpp vehicle_test.cpp
          fleet_test.cpp kml_test.cpp
  DEPS csl_sim_fleet LibXml2::LibXml2 rapidcheck rapidcheck_gtest)
