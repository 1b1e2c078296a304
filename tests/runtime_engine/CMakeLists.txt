csl_test(csl_runtime_engine_tests
  SOURCES
    engine_fixture.cpp
    cycle_timer_test.cpp
    output_write_thread_test.cpp
    outputs_test.cpp
    infrastructure_test.cpp
    rpl_folder_test.cpp
    test_ccs_test.cpp
    publisher_cycle_test.cpp
    durability_test.cpp
    cslrun_test.cpp
    crash_test.cpp
    pre_patch_test.cpp
    journal_test.cpp
    folder_safety_test.cpp
    timed_patches_test.cpp
    port_replay_test.cpp
    signals_test.cpp
    child_process.cpp
  DEPS csl_runtime_engine csl_driver_cslrun csl_runtime_core csl_analysis fmt::fmt)
target_compile_definitions(csl_runtime_engine_tests PRIVATE CSLRUN_PATH="$<TARGET_FILE:cslrun>")
add_dependencies(csl_runtime_engine_tests cslrun)
