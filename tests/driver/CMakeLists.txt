# The command lines: the shared helpers, and end to end in-process: every user-visible
# failure is a clear message and exit 1 (never an uncaught exception).
csl_test(csl_driver_tests
  SOURCES command_line_test.cpp numeric_options_test.cpp read_errors_test.cpp client_commands_test.cpp
  DEPS csl_driver csl_driver_cslc csl_driver_cslexp csl_driver_cslrun csl_sim_runner csl_runtime_engine)
