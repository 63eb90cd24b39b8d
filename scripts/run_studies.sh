#!/usr/bin/env bash
# Regenerates every study of configs/studies/ into results/<study>/ (CSV, summary.json, PNG figures):
# the one command that reproduces every number and figure of results/REPORT.md.
#   scripts/run_studies.sh            (builds into build/ unless MAGSIM_BIN points at a magsim binary)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bin=${MAGSIM_BIN:-}
if [[ -z "$bin" ]]; then
  "$root/scripts/build.sh" >/dev/null
  bin="${MAGSIM_BUILD_DIR:-$root/build}/sim/magsim"
fi
studies=(table2_verification models_along_orbit inclination_sweep altitude_sweep altitude_inclination
         linear_vs_nonlinear maneuver truncation degree_cost detumble_gain sensor_sweep degree_penalty
         determination_vs_model degree_penalty_i45)
for s in "${studies[@]}"; do
  "$bin" study "configs/studies/$s.yaml" --output "results/$s"
  /usr/bin/python3 "$root/scripts/plot_study.py" "results/$s" >/dev/null
done
echo "recommended degree for a 150 nT budget (500 km, 60°, IGRF-14, 2025.0):"
"$bin" field --model IGRF14 --recommend-degree --max-error-nT 150 --output results/degree_cost/recommend_150nT.csv
