csl_test(csl_sim_scenario_tests
  SOURCES scenario_fixture.cpp scenario_test.cpp inputs_test.cpp
  DEPS csl_sim_runner csl_cslrun csl_runtime_engine fmt::fmt)
