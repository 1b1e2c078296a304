csl_test(csl_support_tests
  SOURCES diagnostics_test.cpp file_reader_test.cpp numbers_test.cpp source_test.cpp
          xml_text_test.cpp
  DEPS csl_support)
