csl_test(csl_runtime_core_tests
  SOURCES firing_test.cpp rpl_test.cpp ccs_test.cpp export_test.cpp property_test.cpp
          nesting_limit_test.cpp signal_firing_test.cpp
  DEPS csl_runtime_core csl_frontend rapidcheck rapidcheck_gtest)
