#!/usr/bin/env bash
# scripts/plot_run.py on real run directories. Truth: its documented contract. A run logged at
# every step gives a PNG, and its cumulative roll effort ends on summary.json's integral to the
# logs' 9 digits. A run without logs gives exit status 2, a message naming summary.json, and no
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
