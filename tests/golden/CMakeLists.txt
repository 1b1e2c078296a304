# Golden file tests: each input under check/, to-xml/, to-text/, analyze/, to-promela/ runs through
# `cslc <folder> FILE`; the expected exit code, stdout and stderr are in FILE.expected.
# Regenerate after a deliberate change: scripts/update-golden.sh, then read the diff.
csl_test(golden_tests SOURCES golden_test.cpp DEPS csl_driver_cslc)
