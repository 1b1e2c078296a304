add_library(csl_analysis_test_support STATIC net_fixture.cpp)
target_link_libraries(csl_analysis_test_support PUBLIC csl_analysis csl_frontend GTest::gtest fmt::fmt)
target_compile_definitions(csl_analysis_test_support PRIVATE CSL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
csl_target_warnings(csl_analysis_test_support)

csl_test(analysis_tests
  SOURCES analyze_test.cpp prepatch_test.cpp random_test.cpp dense_patch_test.cpp
          signal_analysis_test.cpp
  DEPS csl_analysis_test_support csl_analysis csl_frontend rapidcheck rapidcheck_gtest fmt::fmt
       nlohmann_json::nlohmann_json)
csl_test(analysis_spin_tests
  SOURCES promela_test.cpp
  DEPS csl_analysis_test_support csl_analysis csl_frontend fmt::fmt)
