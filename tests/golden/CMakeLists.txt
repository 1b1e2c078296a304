# The golden file tests, the one harness for what the tools print: each input under
# check/, to-xml/, to-text/, analyze/, to-promela/ runs through the cslc binary as
# `cslc <folder> FILE`; the expected exit code, stdout and stderr are in FILE.expected.
# ok_ cases must exit 0 and fail_ cases non-zero. Regenerate after a deliberate change:
# scripts/update-golden.sh, then read the diff.
csl_test(golden_tests SOURCES golden_test.cpp DEPS)
target_compile_definitions(golden_tests PRIVATE CSLC_PATH="$<TARGET_FILE:cslc>")
add_dependencies(golden_tests cslc)
