csl_test(csl_roundtrip_tests SOURCES roundtrip_test.cpp dot_test.cpp loader_test.cpp nesting_limit_test.cpp
  DEPS csl_frontend)
