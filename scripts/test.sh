#!/usr/bin/env bash
# Quick start 2: install missing packages, build, and run every test with CTest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
ctest --test-dir "${MAGSIM_BUILD_DIR:-$root/build}" --output-on-failure -j"$(nproc)"
