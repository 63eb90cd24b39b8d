#!/usr/bin/env bash
# Quick start 1: install missing packages, build, and run the main job — the paper maneuver
# (configs/paper_maneuver.yaml), which prints its effort table and writes results/runs/paper_maneuver/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
MAGSIM_BUILD_TARGETS=magsim "$root/scripts/build.sh"   # only the binary: tests and benchmarks are not needed
cd "$root"
exec "${MAGSIM_BUILD_DIR:-$root/build}/sim/magsim" run configs/paper_maneuver.yaml "$@"
