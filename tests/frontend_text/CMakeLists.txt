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
  DEPS csl_frontend_text csl_ir csl_support csl_grammar)
add_executable(frontend_text_scratch /tmp/scratch.cpp)
target_link_libraries(frontend_text_scratch PRIVATE csl_frontend_text csl_ir)
target_include_directories(frontend_text_scratch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(frontend_text_scratch PRIVATE CSL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
