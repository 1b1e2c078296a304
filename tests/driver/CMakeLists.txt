csl_test(csl_driver_tests SOURCES command_line_test.cpp DEPS csl_driver)
