#!/usr/bin/env bash
# Configures (Release by default) and builds magsim into build/ (override with MAGSIM_BUILD_DIR).
# The MPI Monte Carlo driver is on (OpenMPI from scripts/packages.txt); extra arguments go to CMake
# and come last, e.g. scripts/build.sh -DMAGSIM_NATIVE=ON or -DMAGSIM_WITH_MPI=OFF.
# MAGSIM_BUILD_TARGETS="magsim" builds only those targets (the main job needs only the binary;
# the test command builds everything).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MAGSIM_BUILD_DIR:-$root/build}
# ccache, where installed, only caches compiler output (same binaries); it is not a dependency.
# Paths below the checkout are hashed relative to it, so every clone shares one cache.
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=$root
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" -DMAGSIM_WITH_MPI=ON "${launcher[@]}" "$@"
targets=()
for t in ${MAGSIM_BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
