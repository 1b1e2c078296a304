#!/usr/bin/env bash
# Rewrites every tests/golden/**/*.expected from the current cslc. Review the diff.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
cmake --build "$build_dir" --target golden_tests
CSL_UPDATE_GOLDEN=1 "$build_dir/tests/golden/golden_tests" >/dev/null
git status --short tests/golden
