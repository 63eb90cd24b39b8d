#!/usr/bin/env bash
# `cmake --install` gives a self-contained magsim. Truth: the documented install layout and search
# order (README "Install", fieldmodels/model_catalog.hpp): an installed binary, run from a working
# directory outside the repository, with no --data-dir and no MAGSIM_DATA_DIR, finds IGRF14 and
# WMM2025 in <prefix>/share/magsim/data — also after the whole prefix has been moved — and computes
# exactly what the build-tree binary computes from the repository's copy of the same bytes.
# Usage: install_test.sh BUILD_DIR MAGSIM_BUILD_TREE_BINARY WORK_DIR
set -euo pipefail
build=$1 built_magsim=$2 work=$3
rm -rf "$work" && mkdir -p "$work/run"
unset MAGSIM_DATA_DIR
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
mv "$work/prefix" "$work/moved"   # a relocated prefix must still find its data
magsim=$work/moved/bin/magsim
test -x "$magsim"
cd "$work/run"
input='decimal_year,latitude_deg,longitude_deg,altitude_km
2026.5,45,-75,500
2026.5,-60,120,0'
for model in IGRF14 WMM2025; do
  printf '%s\n' "$input" | "$magsim" field --model "$model" > "$model.csv"
  printf '%s\n' "$input" | "$built_magsim" field --model "$model" > "$model.expected.csv"
  cmp "$model.csv" "$model.expected.csv"
  [ "$(wc -l < "$model.csv")" -eq 3 ] || { echo "$model: expected a header and 2 rows"; cat "$model.csv"; exit 1; }
done
# The paper maneuver from a copy of the installed example, shortened; its truth file must be the
# installed one, not the repository's.
cp "$work/moved/share/magsim/configs/paper_maneuver.yaml" .
"$magsim" run paper_maneuver.yaml --quiet --set duration_s=600 --output out
test -s out/summary.json
grep -q "\"truth_model_file\": \"$work/moved/share/magsim/data/igrf/IGRF12.SHC\"" out/summary.json ||
  { echo "summary.json does not name the installed IGRF12:"; grep truth_model_file out/summary.json; exit 1; }
echo "install_test: installed magsim found its data after relocation"
