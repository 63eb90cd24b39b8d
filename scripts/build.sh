#!/usr/bin/env bash
# Configures (Release by default) and builds magsim into build/ (override with MAGSIM_BUILD_DIR).
# Extra arguments go to CMake, e.g. scripts/build.sh -DMAGSIM_NATIVE=ON
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MAGSIM_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" "$@"
cmake --build "$build" -j"$(nproc)"
