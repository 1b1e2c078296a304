# The DDS transport as users run it: cslvehicle, cslfleet and cslrun --dds as processes
# (docs/DDS.md), and cslexp table2 --transport dds (docs/EXPERIMENTS.md). Each test has
# its own DDS domain; every process is killed at the end.
csl_test(csl_dds_tests
  SOURCES dds_process_test.cpp dds_duplicate_id_test.cpp dds_codec_test.cpp
          engine_port_test.cpp dds_table2_test.cpp duplicate_watch_test.cpp
          ../runtime_engine/child_process.cpp ../runtime_engine/engine_fixture.cpp
  DEPS csl_dds csl_sim_runner csl_runtime_engine csl_frontend csl_experiment csl_driver_cslexp
       fmt::fmt)
target_compile_definitions(csl_dds_tests PRIVATE
  CSLRUN_PATH="$<TARGET_FILE:cslrun>" CSLVEHICLE_PATH="$<TARGET_FILE:cslvehicle>"
  CSLFLEET_PATH="$<TARGET_FILE:cslfleet>")
add_dependencies(csl_dds_tests cslrun cslvehicle cslfleet)
