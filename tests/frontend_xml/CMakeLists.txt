csl_test(frontend_xml_tests
  SOURCES
    read_test.cpp
    bad_input_test.cpp
    security_test.cpp
    writer_test.cpp
    generated_test.cpp
    state_test.cpp
    dtd_precheck_test.cpp
    fast_path_test.cpp
    xml_test_support.cpp
  DEPS csl_frontend_xml LibXml2::LibXml2)  # libxml2: the error-handler restoration test
