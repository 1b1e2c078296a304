csl_test(csl_ir_tests
  SOURCES net_test.cpp checker_test.cpp checker_messages_test.cpp primitive_check_test.cpp
          rpl_standalone_test.cpp
          nesting_limit_test.cpp
  DEPS csl_ir)
