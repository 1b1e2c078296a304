# Tests of the text front end: round trips, errors, robustness. Its golden files (dumps,
# canonical prints, diagnostics) are cases of the one golden harness, tests/golden
# (ok_text_* and fail_text_*).
csl_test(frontend_text_tests
  SOURCES
    reader_test.cpp
    printer_test.cpp
    errors_test.cpp
    robustness_test.cpp
    lexical_test.cpp
    fast_path_test.cpp
  DEPS csl_frontend_text csl_ir csl_support csl_grammar)
