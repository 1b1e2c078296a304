#!/usr/bin/env bash
# Rewrites every golden expectation (tests/golden/**/*.expected, the one golden harness)
# from the current cslc. Review the diff. An ok_ case that fails or a fail_ case that
# succeeds is still reported as a failure.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
cmake --build "$build_dir" --target golden_tests cslc
CSL_UPDATE_GOLDEN=1 "$build_dir/tests/golden/golden_tests" --gtest_brief=1
# What changed against the index, and new expectations not yet added:
git diff --stat -- tests/golden
git ls-files --others --exclude-standard tests/golden
