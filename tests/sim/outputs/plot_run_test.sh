#!/usr/bin/env bash
# scripts/plot_run.py on real run directories. Truth: its documented contract. A run logged at
# every step gives a PNG, and its cumulative roll effort ends on summary.json's integral to the
# logs' 9 digits. Every shipped scenario plots (below). A run without logs gives exit status 2, a message naming summary.json, and no
# PNG (not even a temporary).
# Usage: plot_run_test.sh MAGSIM SOURCE_DIR WORK_DIR
set -euo pipefail
magsim=$1 source_dir=$2 work=$3
plot=$source_dir/scripts/plot_run.py
rm -rf "$work" && mkdir -p "$work"

"$magsim" run "$source_dir/configs/paper_maneuver.yaml" --quiet --set duration_s=600 \
  --set output.log_interval_s=0.5 --output "$work/logged"
/usr/bin/python3 "$plot" "$work/logged" > /dev/null
test -s "$work/logged/run.png" || { echo "no run.png"; exit 1; }
/usr/bin/python3 - "$work/logged" "$source_dir/scripts" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[2])
from plot_run import cumulative, read_log  # the curves the script draws
d = sys.argv[1]
summary = json.load(open(f"{d}/summary.json"))
for loop in summary["loops"]:
    log = read_log(f"{d}/{loop['name']}.csv")
    drawn_end = cumulative(log["T_x_Nm"], 0.5)[-1]
    exact = loop["effort_applied_Nms"][0]
    assert abs(drawn_end - exact) <= 1e-8 * exact, (loop["name"], drawn_end, exact)
PY

# Every shipped run scenario (configs/*.yaml that is not a campaign), briefly, at its own log
# interval: a PNG no larger than the script's cap; the effort panels say "APPROXIMATE" exactly when
# the logs are coarser than the step (their titles, read from the figure as drawn); a run with flight
# modes draws its text `mode` column as spans. Truth: the documented contract, and for the coarse
# paper maneuver (1 s logs of a 0.5 s step) that the summed curve really is off summary.json's
# integral (so the note is needed).
for config in "$source_dir"/configs/*.yaml; do
  grep -q '^base:' "$config" && continue  # a Monte Carlo campaign
  name=$(basename "$config" .yaml)
  "$magsim" run "$config" --quiet --set duration_s=900 --output "$work/$name"
  /usr/bin/python3 - "$work/$name" "$source_dir/scripts" <<'PY'
import json, struct, sys
sys.path.insert(0, sys.argv[2])
import matplotlib.figure
import plot_run
d = sys.argv[1]
titles, spans = [], []
def capture(fig, path, **kw):  # record what was drawn, then draw it
    for ax in fig.axes:
        titles.append(ax.get_title())
        spans.extend(p for p in ax.patches)
    return original(fig, path, **kw)
original = matplotlib.figure.Figure.savefig
matplotlib.figure.Figure.savefig = capture
plot_run.main([d])
summary = json.load(open(f"{d}/summary.json"))
scenario = summary["scenario"]
coarse = scenario["output"]["log_interval_s"] != scenario["step_s"]
assert any("APPROXIMATE" in t for t in titles) == coarse, (d, coarse, titles)
assert any(t.startswith("exact") for t in titles) == (not coarse), (d, titles)
if scenario.get("modes"):
    assert spans, f"{d}: modes but no spans drawn"
with open(f"{d}/run.png", "rb") as f:
    width, height = struct.unpack(">II", f.read(24)[16:24])  # the PNG IHDR
assert width <= plot_run.FIGURE_WIDTH_IN * plot_run.DPI + 1 and height <= plot_run.FIGURE_HEIGHT_IN * plot_run.DPI + 1, (width, height)
if d.endswith("paper_maneuver"):
    loop = summary["loops"][0]
    log = plot_run.read_log(f"{d}/{loop['name']}.csv")
    drawn = plot_run.cumulative(log["T_x_Nm"], scenario["output"]["log_interval_s"])[-1]
    assert abs(drawn - loop["effort_applied_Nms"][0]) > 0.01 * loop["effort_applied_Nms"][0], (drawn, loop)
print(d, "ok", width, "x", height)
PY
done

"$magsim" run "$source_dir/configs/paper_maneuver.yaml" --quiet --set duration_s=600 \
  --set output.log_interval_s=0 --output "$work/unlogged"
set +e
message=$(/usr/bin/python3 "$plot" "$work/unlogged" 2>&1 >/dev/null)
status=$?
set -e
test "$status" -eq 2 || { echo "exit status $status, expected 2"; exit 1; }
[[ $message == *"$work/unlogged/summary.json"*"output.log_interval_s = 0"* ]] || { echo "message: $message"; exit 1; }
if ls "$work/unlogged" | grep -q png; then echo "a PNG was left behind"; exit 1; fi
echo "plot_run.py: ok"
