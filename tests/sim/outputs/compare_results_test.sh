#!/usr/bin/env bash
# scripts/compare_results.py, the comparisons of scripts/check_results.sh. Truth: constructed
# directories whose differences are known by construction, and the README against a fresh paper
# maneuver run and the committed mc_orbits runs.csv (must match), then with one number changed in
# each of its checked parts (must fail, naming it).
# Usage: compare_results_test.sh MAGSIM SOURCE_DIR WORK_DIR
set -euo pipefail
magsim=$1 source_dir=$2 work=$3
compare=$source_dir/scripts/compare_results.py
rm -rf "$work" && mkdir -p "$work/a" "$work/b"
expect() {  # expect STATUS FRAGMENT ARGS...: the status, and FRAGMENT in the output
  local want=$1 fragment=$2; shift 2
  set +e
  out=$(/usr/bin/python3 "$compare" "$@" 2>&1)
  status=$?
  set -e
  [[ $status -eq $want && $out == *"$fragment"* ]] || { echo "compare_results $*: status $status, output: $out"; exit 1; }
}
printf 'index,x\n0,1\n1,2\n2,3\n' > "$work/a/runs.csv"
printf '{"a": 1, "wall_time_s": 3, "magsim_version": "x", "model_file": "/one/place/data/igrf/IGRF14.SHC"}\n' > "$work/a/summary.json"
cp "$work/a/runs.csv" "$work/b/"
printf '{"a": 1, "wall_time_s": 9, "magsim_version": "y", "model_file": "/another/data/igrf/IGRF14.SHC"}\n' > "$work/b/summary.json"
echo "journal" > "$work/b/journal.txt"
expect 0 "2 files identical, 0 differences" whole "$work/a/" "$work/b"   # volatile keys, paths and journals ignored
printf 'index,x\n0,1\n1,5\n2,3\n' > "$work/b/runs.csv"
expect 1 "runs.csv (row 3, columns x)" whole "$work/a/" "$work/b"
expect 0 "1 of the first 1 runs identical" prefix "$work/a/" "$work/b" 1
expect 1 "run 1" prefix "$work/a/" "$work/b" 2

"$magsim" run "$source_dir/configs/paper_maneuver.yaml" --output "$work/paper" > "$work/paper.stdout"
runs=$source_dir/results/mc_orbits/runs.csv
expect 0 "0 differences" readme "$source_dir/README.md" "$work/paper.stdout" "$runs"
sed 's/roll+yaw +12.7 %;/roll+yaw +12.8 %;/' "$source_dir/README.md" > "$work/README1.md"
expect 1 "which the README does not show" readme "$work/README1.md" "$work/paper.stdout" "$runs"
sed 's/^| 45° | 0 % | 0 % | +2.5 % (400) |$/| 45° | 0 % | 0 % | +2.7 % (400) |/' "$source_dir/README.md" > "$work/README2.md"
expect 1 "mc_orbits 45°" readme "$work/README2.md" "$work/paper.stdout" "$runs"
sed 's/the interquartile range/the interquartile range/; s/^−11.6 … +15.9 %/−11.9 … +15.9 %/' "$source_dir/README.md" > "$work/README3.md"
expect 1 "median/IQR" readme "$work/README3.md" "$work/paper.stdout" "$runs"
echo "compare_results.py: ok"
