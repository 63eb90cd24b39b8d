#!/usr/bin/env python3
"""Summarise a field source x allocation x rod limit campaign (configs/mc_near_polar.yaml).

Usage: scripts/near_polar_report.py RESULTS_DIR
Reads RESULTS_DIR/runs.csv, prints a Markdown table and writes RESULTS_DIR/near_polar.png.
A loop fails when its status is not ok or it did not converge (final error > 1 deg). The penalty is
100 (E - E_ideal) / E_ideal of the roll + yaw applied effort against the run's ideal loop (T_c
applied directly), over the runs where that loop converged.
"""
import csv
import os
import sys

SOURCES = ["dipole", "igrf", "mag"]


def percentile(values, q):
    if not values:
        return float("nan")
    v = sorted(values)
    pos = (len(v) - 1) * q
    lo = int(pos)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: near_polar_report.py RESULTS_DIR")
    path = os.path.join(sys.argv[1], "runs.csv")
    try:
        rows = list(csv.DictReader(open(path, newline="")))
    except OSError as e:
        sys.exit(f"{path}: {e}")
    cells = {}
    for r in rows:
        key = (r["inclination"], r["allocation"], r["rod_limit"])
        cell = cells.setdefault(key, {s: {"n": 0, "fail": 0, "pen": []} for s in SOURCES})
        ideal = float(r["ideal_effort_roll_Nms"] or "nan") + float(r["ideal_effort_yaw_Nms"] or "nan")
        for s in SOURCES:
            c = cell[s]
            c["n"] += 1
            ok = r[f"{s}_status"] == "ok" and r[f"{s}_converged"] == "1"
            if not ok:
                c["fail"] += 1
                continue
            e = float(r[f"{s}_effort_roll_Nms"]) + float(r[f"{s}_effort_yaw_Nms"])
            c["pen"].append(100.0 * (e - ideal) / ideal)
    print("| inclination | allocation | rod limit | " + " | ".join(
        f"{s} fail / p50 / p90 penalty" for s in SOURCES) + " |")
    print("|---|---|---|" + "---|" * len(SOURCES))
    for key in sorted(cells):
        cell = cells[key]
        parts = []
        for s in SOURCES:
            c = cell[s]
            parts.append(f"{100.0 * c['fail'] / c['n']:.0f} % / {percentile(c['pen'], 0.5):+.0f} % / "
                         f"{percentile(c['pen'], 0.9):+.0f} %")
        print(f"| {key[0]} | {key[1]} | {key[2]} | " + " | ".join(parts) + " |")
    print(f"\n{len(rows)} runs, {len(cells)} cells")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot")
        return
    incs = sorted({k[0] for k in cells})
    fig, axes = plt.subplots(1, len(incs), figsize=(5 * len(incs), 4.5), sharey=True)
    for ax, inc in zip(axes, incs):
        keys = [k for k in sorted(cells) if k[0] == inc]
        labels = [f"{k[1]}\n{k[2]}" for k in keys]
        x = range(len(keys))
        for j, s in enumerate(SOURCES):
            ax.bar([i + (j - 1) * 0.27 for i in x], [100.0 * cells[k][s]["fail"] / cells[k][s]["n"] for k in keys],
                   width=0.27, label=s)
        ax.set_xticks(list(x))
        ax.set_xticklabels(labels, rotation=90, fontsize=7)
        ax.set_title(inc)
        ax.set_ylabel("failed runs [%]")
    axes[0].legend()
    fig.tight_layout()
    out = os.path.join(sys.argv[1], "near_polar.png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
