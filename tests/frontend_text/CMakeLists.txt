# Tests of the text front end: golden files under data/ (valid/ with expected dumps and
# canonical prints, errors/ with expected diagnostics inline), round trips, robustness.
# Set CSL_UPDATE_GOLDEN=1 to rewrite the expected files of data/valid (review the diff).
csl_test(frontend_text_tests
  SOURCES
    reader_test.cpp
    golden_test.cpp
    printer_test.cpp
    errors_test.cpp
    robustness_test.cpp
    lexical_test.cpp
    fast_path_test.cpp
  DEPS csl_frontend_text csl_ir csl_support csl_grammar)
