csl_test(csl_sim_scenario_tests
  SOURCES scenario_fixture.cpp scenario_test.cpp inputs_test.cpp cslrun_command_test.cpp restart_test.cpp
          signal_scenario_test.cpp
          ../runtime_engine/child_process.cpp ../runtime_engine/engine_fixture.cpp
  DEPS csl_sim_runner csl_driver_cslrun csl_runtime_engine fmt::fmt)
target_compile_definitions(csl_sim_scenario_tests PRIVATE CSLRUN_PATH="$<TARGET_FILE:cslrun>")
add_dependencies(csl_sim_scenario_tests cslrun)
