#!/usr/bin/env bash
# Installs what CSL needs on Debian 12 (as root, or through sudo), then configures and
# builds it. Idempotent: packages already installed are skipped, the build is incremental.
#   scripts/setup.sh [BUILD_DIR [CMAKE_OPTION...]]      (default: build)
# CMAKE_OPTIONs (e.g. -DCSL_BUILD_BENCH=OFF) are passed to the configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
cmake_options=("${@:2}")

packages=(
  cmake ninja-build g++ pkg-config git
  libxml2-dev libxml2-utils
  antlr4 libantlr4-runtime-dev uuid-dev
  libeigen3-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libgeographiclib-dev libsqlite3-dev libsleef-dev libcpp-httplib-dev libssl-dev
  curl sqlite3
  libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev
  graphviz spin gcc
  chromium cyclonedds-dev cyclonedds-tools
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: run as root (or install sudo): apt-get install ${missing[*]}" >&2; exit 1; }
    as_root=(sudo)
  fi
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The LSP client test (tests/lsp) runs under Node.js with its npm packages. Node 18 or
# later is enough (Debian 12's nodejs and npm); an existing node (e.g. NodeSource's,
# which bundles npm) is kept.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "setup: installing nodejs npm" >&2
  as_root=()
  [ "$(id -u)" -ne 0 ] && as_root=(sudo)
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
# The operator page's libraries (server/page: d3, @viz-js/viz, embedded into cslrun at
# build time) and its browser tests' driver (tests/page: playwright-core, with Debian's
# chromium above; it never downloads a browser).
for dir in tests/lsp server/page tests/page; do
  if [ ! -d "$dir/node_modules" ]; then
    (cd "$dir" && npm ci --no-audit --no-fund)
  fi
done

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCSL_WERROR=ON "${cmake_options[@]}" >/dev/null
cmake --build "$build_dir" -j "$jobs"
