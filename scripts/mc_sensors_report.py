#!/usr/bin/env python3
"""Failure fractions and mag/dipole vs igrf penalties per inclination of a configs/mc_sensors.yaml campaign.

Usage: scripts/mc_sensors_report.py RESULTS_DIR  (reads RESULTS_DIR/runs.csv, prints a Markdown table)."""
import csv, sys, statistics as st
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
def pct(v, q):
    v = sorted(v); 
    if not v: return float('nan')
    p = (len(v)-1)*q; lo = int(p); hi = min(lo+1, len(v)-1); return v[lo] + (v[hi]-v[lo])*(p-lo)
print("| inclination | runs | dipole fail | igrf fail | mag fail | mag vs igrf roll+yaw penalty p10 / p50 / p90 (both converged) | dipole vs igrf p50 |")
print("|---|---|---|---|---|---|---|")
for inc in ["sso", "i75", "i45"]:
    R = [r for r in rows if r["inclination"] == inc]
    f = lambda s: sum(1 for r in R if not (r[s+"_status"] == "ok" and r[s+"_converged"] == "1"))
    ok = lambda r, s: r[s+"_status"] == "ok" and r[s+"_converged"] == "1"
    E = lambda r, s: float(r[s+"_effort_roll_Nms"]) + float(r[s+"_effort_yaw_Nms"])
    pm = [100*(E(r,"mag")-E(r,"igrf"))/E(r,"igrf") for r in R if ok(r,"mag") and ok(r,"igrf")]
    pd = [100*(E(r,"dipole")-E(r,"igrf"))/E(r,"igrf") for r in R if ok(r,"dipole") and ok(r,"igrf")]
    n = len(R)
    print(f"| {inc} | {n} | {100*f('dipole')/n:.0f} % | {100*f('igrf')/n:.0f} % | {100*f('mag')/n:.0f} % | {pct(pm,.1):+.1f} / {pct(pm,.5):+.1f} / {pct(pm,.9):+.1f} % ({len(pm)}) | {pct(pd,.5):+.1f} % ({len(pd)}) |")
