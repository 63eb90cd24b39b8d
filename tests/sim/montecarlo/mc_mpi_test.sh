#!/usr/bin/env bash
# MPI campaign == single-process campaign (docs/montecarlo.md "MPI"): a tiny campaign on 2 ranks
# with dynamic scheduling must write byte-identical runs.csv and summary.json to `magsim mc` alone.
# Usage: mc_mpi_test.sh MAGSIM MPIEXEC SOURCE_DIR WORK_DIR
set -euo pipefail
magsim=$1 mpiexec=$2 source_dir=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
cat > "$work/mc.yaml" <<YAML
base: $source_dir/configs/paper_maneuver.yaml
runs: 12
seed: 11
set: [duration_s=200]
dispersions:
  - name: inclination
    grid:
      - {label: sso, set: {orbit.sun_synchronous: true}}
      - {label: i45, set: {orbit.sun_synchronous: false, orbit.inclination_deg: 45}}
  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}
  - {key: epoch, date_uniform: {from: 2015-01-01, to: 2019-12-31}}
YAML
"$magsim" mc "$work/mc.yaml" --threads 1 --quiet --output "$work/single"
"$mpiexec" --oversubscribe --allow-run-as-root -n 2 "$magsim" mc "$work/mc.yaml" --quiet --output "$work/mpi"
for f in runs.csv summary.json histogram.csv; do
  cmp "$work/single/$f" "$work/mpi/$f" || { echo "mc_mpi_test: $f differs between 1 process and 2 ranks"; exit 1; }
done
echo "mc_mpi_test: 2-rank campaign identical to the single-process one"
