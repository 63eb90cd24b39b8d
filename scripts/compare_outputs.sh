#!/usr/bin/env bash
# Runs every shipped scenario, a prefix of every Monte Carlo campaign and every study with two magsim
# binaries and compares what they write, file by file:
#   scripts/compare_outputs.sh OLD NEW [WORKDIR]
# OLD and NEW are magsim binaries, or git revisions (anything `git rev-parse` takes), which are then
# built (the magsim target only) in a temporary worktree with the same compiler flags as
# scripts/build.sh. CSV logs, summary.csv, runs.csv, histogram.csv and study CSVs must be identical
# byte for byte. JSON files are compared after removing what differs between two runs of the same
# binary (wall_time_s) and, with --ignore-echo, what a redesign may legitimately change: the
# magsim_version and the echoed configuration (`scenario`, `spec`, `config_file`). Exit 0 when
# everything matches, 1 otherwise (each difference is listed).
#   --runs N        Monte Carlo prefix length (default 40 runs per campaign)
#   --quick         skip the studies (the slowest part, ~1 min)
#   --ignore-echo   see above
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=40
quick=0
ignore_echo=0
args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --quick) quick=1; shift ;;
    --ignore-echo) ignore_echo=1; shift ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
if [[ ${#args[@]} -lt 2 ]]; then
  echo "usage: scripts/compare_outputs.sh [--runs N] [--quick] [--ignore-echo] OLD NEW [WORKDIR]" >&2
  exit 2
fi
work=${args[2]:-$(mktemp -d /tmp/magsim-compare.XXXXXX)}
mkdir -p "$work"

# A binary path as it is, or a revision built in a worktree under $work.
resolve() {
  local what=$1 tag=$2
  if [[ -x "$what" && -f "$what" ]]; then
    realpath "$what"
    return
  fi
  local rev
  rev=$(git -C "$root" rev-parse --verify "$what^{commit}") || { echo "compare_outputs: $what is neither a binary nor a revision" >&2; exit 2; }
  local tree="$work/src-$tag"
  rm -rf "$tree"
  git -C "$root" worktree add --detach "$tree" "$rev" > /dev/null 2>&1
  local launcher=()
  if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); export CCACHE_BASEDIR=$tree; fi
  cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DMAGSIM_BUILD_TESTS=OFF -DMAGSIM_BUILD_BENCH=OFF \
    "${launcher[@]}" > "$work/build-$tag.log" 2>&1
  cmake --build "$tree/build" --target magsim -j"$(nproc)" >> "$work/build-$tag.log" 2>&1 ||
    { echo "compare_outputs: building $what failed (see $work/build-$tag.log)" >&2; exit 2; }
  echo "$tree/build/sim/magsim"
}

old=$(resolve "${args[0]}" old)
new=$(resolve "${args[1]}" new)
echo "compare_outputs: old = $old"
echo "compare_outputs: new = $new"
echo "compare_outputs: outputs in $work"

scenarios=(paper_maneuver cubesat_detumble detumble_then_point wheel_unloading)
campaigns=(mc_orbits mc_detumble mc_near_polar mc_sensors mc_tle)
studies=(table2_verification models_along_orbit inclination_sweep altitude_sweep altitude_inclination
         linear_vs_nonlinear maneuver truncation degree_cost detumble_gain sensor_sweep)

produce() {
  local bin=$1 out=$2
  rm -rf "$out"
  mkdir -p "$out"
  (
    cd "$root"
    for s in "${scenarios[@]}"; do
      "$bin" run "configs/$s.yaml" --quiet --output "$out/run/$s" > "$out/run-$s.stdout"
      "$bin" orbit "configs/$s.yaml" --output "$out/orbit-$s.csv"
    done
    # magsim field on a grid of points (geodetic and geocentric) and its degree recommendation
    /usr/bin/python3 -c '
import itertools
print("decimal_year,latitude_deg,longitude_deg,altitude_km")
for y, lat, lon, h in itertools.product([2015.5, 2019.25], range(-90, 91, 30), range(-180, 181, 60), [0, 500, 35786]):
    print(f"{y},{lat},{lon},{h}")' > "$out/points.csv"
    "$bin" field --model IGRF13 --input "$out/points.csv" --output "$out/field-igrf13.csv"
    "$bin" field --model WMM2015 --degree 7 --input "$out/points.csv" --output "$out/field-wmm2015-7.csv"
    sed '1s/altitude_km/radius_km/; 2,$s/,0$/,6371.2/; 2,$s/,500$/,6878.137/; 2,$s/,35786$/,42164/' "$out/points.csv" > "$out/points-geocentric.csv"
    "$bin" field --model IGRF14 --coords geocentric --input "$out/points-geocentric.csv" --output "$out/field-geocentric.csv"
    "$bin" field --model IGRF14 --recommend-degree --max-error-nT 150 --output "$out/recommend.csv" 2> /dev/null
    for m in "${campaigns[@]}"; do
      "$bin" mc "configs/$m.yaml" --runs "$runs" --threads 2 --quiet --output "$out/mc/$m" 2> /dev/null
      rm -f "$out/mc/$m/journal.txt"  # completion order of the threads, not a result
    done
    if [[ $quick -eq 0 ]]; then
      for s in "${studies[@]}"; do
        "$bin" study "configs/studies/$s.yaml" --threads 2 --output "$out/study/$s" > /dev/null 2>&1
      done
    fi
  )
}

produce "$old" "$work/old"
produce "$new" "$work/new"

/usr/bin/python3 - "$work/old" "$work/new" "$ignore_echo" <<'EOF'
import csv, io, json, os, re, sys
old_root, new_root, ignore_echo = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
volatile = {"wall_time_s"}
# Timings the degree_cost study measures: they differ between any two runs.
timing = re.compile(r".*ns_per_eval$")
echo = {"scenario", "resolved", "spec", "config_file", "magsim_version", "scenario_file"}

def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items()
                if k not in volatile and not timing.match(k) and not (ignore_echo and k in echo)}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x

def header(data):
    return data.split(b"\n", 1)[0].decode().split(",")

def without_timings(data):
    rows = list(csv.reader(io.StringIO(data.decode())))
    keep = [i for i, h in enumerate(rows[0]) if not timing.match(h)]
    return [[r[i] for i in keep if i < len(r)] for r in rows]

def files(top):
    out = set()
    for d, _, names in os.walk(top):
        for n in names:
            out.add(os.path.relpath(os.path.join(d, n), top))
    return out

old_files, new_files = files(old_root), files(new_root)
bad = 0
for f in sorted(old_files - new_files):
    print(f"only in old: {f}"); bad += 1
for f in sorted(new_files - old_files):
    if ignore_echo and os.path.basename(f) == "scenario.yaml":
        continue  # the resolved-config echo a redesign adds
    print(f"only in new: {f}"); bad += 1
same = 0
for f in sorted(old_files & new_files):
    a = open(os.path.join(old_root, f), "rb").read()
    b = open(os.path.join(new_root, f), "rb").read()
    if f.endswith(".json"):
        if strip(json.loads(a)) != strip(json.loads(b)):
            print(f"differs: {f}"); bad += 1
            continue
    elif f.endswith(".csv") and any(timing.match(h) for h in header(a)):
        if without_timings(a) != without_timings(b):
            print(f"differs: {f}"); bad += 1
            continue
    elif f.endswith(".stdout"):
        # the effort table's first line says how long the run took
        wall = re.compile(rb"steps in [0-9.]+ s")
        if wall.sub(b"", a) != wall.sub(b"", b):
            print(f"differs: {f}"); bad += 1
            continue
    elif a != b:
        print(f"differs: {f}"); bad += 1
        continue
    same += 1
print(f"compare_outputs: {same} files identical, {bad} differences")
sys.exit(1 if bad else 0)
EOF
