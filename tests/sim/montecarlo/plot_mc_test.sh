#!/usr/bin/env bash
# scripts/plot_mc.py on campaigns with different dispersions and loop names. Truth: its documented
# contract. Each gives its three figures (the failure figure alone without a finite penalty) no larger than the script's
# caps, and the loops it draws are the ones runs.csv has: a campaign with three model loops of user
# names and no choice/grid dispersion, a grid campaign (mc_orbits' first runs) grouped by its grid and
# by the epoch (a column of distinct dates, binned), and the detumble campaign's first runs.
# Usage: plot_mc_test.sh MAGSIM SOURCE_DIR WORK_DIR
set -euo pipefail
magsim=$1 source_dir=$2 work=$3
plot=$source_dir/scripts/plot_mc.py
rm -rf "$work" && mkdir -p "$work"
short=(--set duration_s=300 --threads 2 --quiet)

cat > "$work/named.yaml" <<YAML
base: $source_dir/configs/paper_maneuver.yaml
runs: 12
seed: 7
set:
  - "loops=[{name: coarse, actuation: allocation, model: {model: IGRF12, kind: dipole}}, {name: middle, actuation: allocation, model: {model: IGRF12, kind: degree, degree: 3}}, {name: fine, actuation: allocation, model: {model: IGRF12, kind: reference}}]"
  - "penalty.reference=fine"
dispersions:
  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}
YAML
"$magsim" mc "$work/named.yaml" "${short[@]}" --output "$work/named"
"$magsim" mc "$source_dir/configs/mc_orbits.yaml" --runs 10 "${short[@]}" --output "$work/orbits"
"$magsim" mc "$source_dir/configs/mc_detumble.yaml" --runs 4 --threads 2 --quiet --output "$work/detumble"

check() {  # check DIR LOOPS... -- ARGS...: plot, then the PNG sizes and the loops drawn
  local dir=$1; shift
  local loops=()
  while [[ $1 != -- ]]; do loops+=("$1"); shift; done
  shift
  /usr/bin/python3 - "$dir" "$source_dir/scripts" "${loops[*]}" "$@" <<'PY'
import glob, os, struct, sys
sys.path.insert(0, sys.argv[2])
import matplotlib.figure
import plot_mc
d, expected = sys.argv[1], sys.argv[3].split()
drawn = set()
def capture(fig, path, **kw):
    for ax in fig.axes:
        legend = ax.get_legend()
        if legend and os.path.basename(path).startswith("failure_by"):
            drawn.update(t.get_text() for t in legend.get_texts())
    return original(fig, path, **kw)
original = matplotlib.figure.Figure.savefig
matplotlib.figure.Figure.savefig = capture
for old in glob.glob(f"{d}/*.png"):
    os.remove(old)
sys.argv = ["plot_mc.py", d] + sys.argv[4:]
plot_mc.main()
assert drawn == set(expected), (drawn, expected)
# Three figures when some run has a finite roll+yaw penalty and both loops it compares converged,
# else the failure figure alone. The plain penalty_ columns compare the headline loop (the first
# loop with penalty columns of its own, docs/montecarlo.md) with summary.json's reference.
import csv, json
rows = list(csv.DictReader(open(f"{d}/runs.csv")))
reference = json.load(open(f"{d}/summary.json"))["dipole_not_converged"].get("reference", "igrf")
header = rows[0].keys() if rows else []
headline = next((c[: -len("_penalty_roll_yaw_pct")] for c in header
                 if c.endswith("_penalty_roll_yaw_pct") and "_vs_ideal" not in c), "dipole")
penalised = any(r.get("penalty_roll_yaw_pct", "") not in ("", "nan") and
                all(r.get(f"{lp}_status") == "ok" and r.get(f"{lp}_converged") == "1" for lp in (headline, reference))
                for r in rows)
pngs = glob.glob(f"{d}/*.png")
assert len(pngs) == (3 if penalised else 1), (pngs, penalised)
for p in pngs:
    with open(p, "rb") as f:
        width, height = struct.unpack(">II", f.read(24)[16:24])
    assert width <= plot_mc.MAX_WIDTH_IN * plot_mc.DPI + 1 and height <= plot_mc.MAX_HEIGHT_IN * plot_mc.DPI + 1, (p, width, height)
print(d, sys.argv[2:], "ok")
PY
}
check "$work/named" coarse middle fine --
check "$work/named" coarse middle fine -- --group orbit.raan_deg
check "$work/orbits" ideal dipole igrf --
check "$work/orbits" ideal dipole igrf -- --group epoch
check "$work/detumble" dipole igrf --
set +e
message=$(/usr/bin/python3 "$plot" "$work/orbits" --group no_such_column 2>&1 >/dev/null)
status=$?
set -e
test "$status" -eq 2 || { echo "exit status $status, expected 2"; exit 1; }
[[ $message == *"runs.csv: no column no_such_column"* ]] || { echo "message: $message"; exit 1; }
echo "plot_mc.py: ok"
