csl_test(csl_support_tests
  SOURCES diagnostics_test.cpp numbers_test.cpp source_test.cpp
  DEPS csl_support)
