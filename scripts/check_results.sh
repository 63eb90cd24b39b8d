#!/usr/bin/env bash
# Regenerates every committed result under results/ with the current magsim and fails on any
# difference; also checks the README numbers that come from results.
#   scripts/check_results.sh [--full] [--update] [--only NAME,NAME] [--bin MAGSIM] [--threads N]
# What is regenerated, at the committed settings (the configs the results were made from):
#   studies     every configs/studies/*.yaml with a results/<study>/ directory; detumble_gain
#               (888 runs of 8 h, minutes) only with --full; degree_penalty, degree_penalty_i45 and
#               determination_vs_model (224, 192 and 144 closed-loop runs of 16 loops) take ≈ 3.5 min
#               of CPU together
#   degree_cost/recommend_150nT.csv   `magsim field --recommend-degree` as scripts/run_studies.sh
#   campaigns   results/mc_*: mc_detumble whole; mc_orbits, mc_near_polar and mc_sensors as a
#               prefix of PREFIX_RUNS runs (run i depends only on (seed, i), so the first N rows of
#               a prefix are the first N rows of the whole campaign), whole with --full
#   paper_maneuver/checks.md          scripts/paper_maneuver_checks.py
#   README      the paper maneuver's effort table and penalty line (a fresh run), and the
#               mc_orbits table and median/IQR sentence (from the committed runs.csv, which the
#               campaign check ties to the binary)
# Compared: CSV files byte for byte (degree_cost's measured ns_per_eval columns removed); JSON after
# removing wall_time_s, magsim_version, measured timings, and the directory part of absolute
# paths (a checkout's location); a prefix only by its runs.csv rows. Not compared: PNG figures
# (they depend on matplotlib and fonts; --update redraws them), journal.txt (completion order of
# the threads), results/REPORT.md prose (its numbers are quoted from the files checked here).
# --update copies what differs into results/ (then commit it). --only limits the check to these
# results/ directories (and skips the README check unless it names README). Exit 0 when everything matches,
# 1 on a difference (each listed), 2 on a usage or build error.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
full=0
update=0
threads=2
bin=${MAGSIM_BIN:-}
PREFIX_RUNS=${MAGSIM_CHECK_PREFIX_RUNS:-100}
only=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --full) full=1; shift ;;
    --update) update=1; shift ;;
    --bin) bin=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --only) only=",$2,"; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "check_results: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [[ -z "$bin" ]]; then
  bin="$root/build/sim/magsim"
  [[ -x "$bin" ]] || { echo "check_results: no $bin: build the magsim target or pass --bin" >&2; exit 2; }
fi
work=$(mktemp -d /tmp/magsim-check-results.XXXXXX)
trap 'rm -rf "$work"' EXIT
start=$(date +%s)
selected() { [[ -z $only || $only == *",$1,"* ]]; }
bad=0
adopt() {  # adopt COMMITTED_DIR NEW_DIR: with --update, the new files replace the committed ones
  if [[ $update -eq 1 ]]; then
    find "$2" -name journal.txt -delete
    rm -f "$1"/journal.txt
    cp "$2"/* "$1"/
    echo "check_results: updated $1"
  fi
}

# Studies.
for dir in results/*/; do
  name=$(basename "$dir")
  selected "$name" || continue
  config="configs/studies/$name.yaml"
  [[ -f "$config" ]] || continue
  if [[ $name == detumble_gain && $full -eq 0 ]]; then
    echo "check_results: $name skipped (minutes; --full checks it)"
    continue
  fi
  "$bin" study "$config" --threads "$threads" --output "$work/$name" > /dev/null
  if [[ $name == degree_cost ]]; then
    "$bin" field --model IGRF14 --recommend-degree --max-error-nT 150 --output "$work/$name/recommend_150nT.csv" 2> /dev/null
  fi
  if ! /usr/bin/python3 "$root/scripts/compare_results.py" whole "$dir" "$work/$name"; then
    bad=1
    if [[ $update -eq 1 ]]; then
      adopt "$dir" "$work/$name"
      /usr/bin/python3 "$root/scripts/plot_study.py" "$dir" > /dev/null
    fi
  fi
done

# Monte Carlo campaigns.
for dir in results/mc_*/; do
  name=$(basename "$dir")
  selected "$name" || continue
  runs=()
  kind=whole
  if [[ $full -eq 0 && $name != mc_detumble ]]; then
    runs=(--runs "$PREFIX_RUNS")
    kind=prefix
  fi
  "$bin" mc "configs/$name.yaml" "${runs[@]}" --threads "$threads" --quiet --output "$work/$name" 2> /dev/null
  if ! /usr/bin/python3 "$root/scripts/compare_results.py" "$kind" "$dir" "$work/$name" "$PREFIX_RUNS"; then
    bad=1
    if [[ $update -eq 1 && $kind == whole ]]; then
      adopt "$dir" "$work/$name"
    elif [[ $update -eq 1 ]]; then
      echo "check_results: $dir differs in its prefix: regenerate it whole with --full --update"
    fi
  fi
done

# The paper maneuver's sensitivity checks.
if selected paper_maneuver; then
/usr/bin/python3 scripts/paper_maneuver_checks.py "$bin" > "$work/checks.md"
if ! cmp -s "$work/checks.md" results/paper_maneuver/checks.md; then
  echo "differs: results/paper_maneuver/checks.md"
  diff results/paper_maneuver/checks.md "$work/checks.md" | head -20 || true
  bad=1
  [[ $update -eq 1 ]] && cp "$work/checks.md" results/paper_maneuver/checks.md
fi
fi

# README numbers.
if selected README; then
  "$bin" run configs/paper_maneuver.yaml --output "$work/paper_maneuver" > "$work/paper_maneuver.stdout"
  /usr/bin/python3 "$root/scripts/compare_results.py" readme README.md "$work/paper_maneuver.stdout" results/mc_orbits/runs.csv || bad=1
fi

echo "check_results: done in $(( $(date +%s) - start )) s ($([[ $full -eq 1 ]] && echo full || echo "prefix of $PREFIX_RUNS runs for the long campaigns"))"
if [[ $bad -ne 0 ]]; then
  echo "check_results: FAILED: committed results differ from what this magsim produces$([[ $update -eq 1 ]] && echo " (updated: review and commit)")"
  exit 1
fi
echo "check_results: every checked result matches"
