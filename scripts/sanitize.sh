#!/usr/bin/env bash
# Builds magsim, its tests and the fuzz targets with clang, AddressSanitizer and UBSan into
# build-sanitize/ (override with MAGSIM_SANITIZE_BUILD_DIR), then runs the whole CTest suite there.
# Any ASan or UBSan report fails its test (-fno-sanitize-recover). Not built here, with the reason:
#   - the MPI driver (MAGSIM_WITH_MPI=OFF): OpenMPI's own allocations are not instrumented and
#     LeakSanitizer reports them; the MPI test runs in the ordinary build (scripts/test.sh);
#   - the benchmarks: timings under a sanitizer mean nothing.
# Extra arguments go to ctest, e.g. scripts/sanitize.sh -R Interrupt
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${MAGSIM_SANITIZE_BUILD_DIR:-$root/build-sanitize}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); export CCACHE_BASEDIR=$root; fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_COMPILER=clang++ \
  -DMAGSIM_SANITIZE=ON -DMAGSIM_FUZZ=ON -DMAGSIM_WITH_MPI=OFF -DMAGSIM_BUILD_BENCH=OFF "${launcher[@]}"
cmake --build "$build" -j"$(nproc)"
# halt_on_error: the first report fails the test; detect_leaks: a leak is a failure too.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Sanitized code runs 2-5x slower: the per-test timeout is raised accordingly.
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 1500 "$@"
