#!/usr/bin/env python3
"""Sensitivity checks of the paper maneuver (configs/paper_maneuver.yaml), printed as Markdown:
  1. step-size convergence: integration step = control period = 1, 0.5, 0.25, 0.125 s;
  2. the dipole-vs-igrf penalty across the RAAN (everything else as in the config).
Usage: scripts/paper_maneuver_checks.py [path/to/magsim] > results/paper_maneuver/checks.md
"""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MAGSIM = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "sim", "magsim")
CONFIG = os.path.join(ROOT, "configs", "paper_maneuver.yaml")


def run(*sets):
    with tempfile.TemporaryDirectory() as out:
        cmd = [MAGSIM, "run", CONFIG, "--quiet", "--output", out, "--set", "output.log_interval_s=0"]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True)
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)


def loop(summary, name):
    return next(l for l in summary["loops"] if l["name"] == name)


def fmt(v, spec="+.1f"):
    """A penalty in percent; n/a where magsim computed none (a loop did not finish with status ok)."""
    return "n/a" if v is None else format(v, spec) + " %"


def describe(l):
    if l["status"] != "ok":
        return l["status"]
    return "yes" if l["converged"] else "no"


print("### Step-size convergence (step = control period)\n")
print("| step [s] | igrf roll+yaw effort [N·m·s] | dipole roll+yaw effort [N·m·s] | dipole effort [A·m²·s] | "
      "penalty roll+yaw | penalty dipole effort |")
print("|---|---|---|---|---|---|")
for step in ["1", "0.5", "0.25", "0.125"]:
    s = run(f"step_s={step}", f"controller.control_period_s={step}")
    r, d = loop(s, "igrf"), loop(s, "dipole")
    ry = lambda l: l["effort_applied_Nms"][0] + l["effort_applied_Nms"][2]
    p = s["penalty_percent"]
    print(f"| {step} | {ry(r):.5g} | {ry(d):.5g} | {d['dipole_effort_Am2s']:.5g} | {fmt(p['roll_yaw'])} | "
          f"{fmt(p['dipole_effort'])} |")

print("\n### Penalty across the RAAN\n")
print("| RAAN [°] | penalty roll | penalty yaw | penalty roll+yaw | penalty dipole effort | dipole loop converged | "
      "igrf loop converged | near-singular steps dipole/igrf |")
print("|---|---|---|---|---|---|---|---|")
for raan in range(0, 360, 30):
    s = run(f"orbit.raan_deg={raan}")
    p = s["penalty_percent"]
    d, r = loop(s, "dipole"), loop(s, "igrf")
    print(f"| {raan} | {fmt(p['roll'])} | {fmt(p['yaw'])} | {fmt(p['roll_yaw'])} | {fmt(p['dipole_effort'])} | "
          f"{describe(d)} | {describe(r)} | {d['near_singular_steps']}/{r['near_singular_steps']} |")
