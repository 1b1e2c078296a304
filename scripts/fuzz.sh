#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for a bounded
# time on a seed corpus made from the examples and the test inputs.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 30)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
command -v clang++ >/dev/null || { echo "fuzz: needs clang (apt-get install clang)" >&2; exit 1; }
flags="-fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-omit-frame-pointer"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCSL_BUILD_FUZZ=ON -DCSL_BUILD_TESTS=OFF -DCSL_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="$flags" >/dev/null
cmake --build build-fuzz --target xml_fuzzer text_fuzzer
for target in xml_fuzzer text_fuzzer; do
  corpus=build-fuzz/corpus-$target
  mkdir -p "$corpus"
  find examples tests -type f \( -name '*.xml' -o -name '*.csl' \) -size -64k -exec cp {} "$corpus"/ \;
  echo "fuzz: $target for ${seconds}s"
  build-fuzz/fuzz/$target -max_total_time="$seconds" -max_len=65536 -timeout=10 "$corpus"
done
