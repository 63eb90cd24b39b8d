#!/usr/bin/env python3
"""Plots of a `magsim mc` campaign grouped by a choice/grid column (default: inclination).

usage: scripts/plot_mc.py [RESULTS_DIR] [--group COLUMN] [--penalty COLUMN]
Reads RESULTS_DIR/runs.csv (default results/mc_orbits) and writes next to it
  penalty_hist_by_<group>.png   histogram of the penalty per group over the runs whose dipole and
                                igrf loops both converged (summary.json "penalties_converged"): a
                                loop that did not converge has no meaningful effort to compare
  penalty_vs_raan.png           the same penalties against RAAN, one colour per group; the RAAN of
                                every non-converged dipole loop is marked along the top
  failure_by_<group>.png        fraction of simulated runs whose dipole loop did not converge
                                (non-finite or final error above tolerance), with 95 % Wilson bounds
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def wilson(k, n, z=1.96):
    """95 % Wilson score interval of a binomial fraction k/n."""
    if n == 0:
        return 0.0, 0.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def quantile(sorted_values, q):
    """Type-7 quantile, as summary.json."""
    pos = q * (len(sorted_values) - 1)
    i = int(math.floor(pos))
    if i + 1 >= len(sorted_values):
        return sorted_values[-1]
    return sorted_values[i] + (pos - i) * (sorted_values[i + 1] - sorted_values[i])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results", nargs="?", default="results/mc_orbits")
    ap.add_argument("--group", default="inclination")
    ap.add_argument("--penalty", default="penalty_roll_yaw_pct")
    args = ap.parse_args()

    with open(os.path.join(args.results, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    groups = []
    for r in rows:
        if r[args.group] not in groups:
            groups.append(r[args.group])

    def converged(r):
        return (r["dipole_status"] == "ok" and r["igrf_status"] == "ok" and r["dipole_converged"] == "1"
                and r["igrf_converged"] == "1" and r[args.penalty] not in ("", "nan"))

    def dipole_failed(r):
        return r["status"] != "error" and (r["dipole_status"] != "ok" or r["dipole_converged"] != "1")

    ok = [r for r in rows if converged(r)]
    values = sorted(float(r[args.penalty]) for r in ok)
    # Shared axis over the central 98 % so one diverging run does not squash the plot.
    lo, hi = quantile(values, 0.01), quantile(values, 0.99)
    label = args.penalty.replace("penalty_", "").replace("_pct", "").replace("_", "+")

    fig, axes = plt.subplots(len(groups), 1, figsize=(7, 1.9 * len(groups)), sharex=True)
    bins = [lo + (hi - lo) * i / 40 for i in range(41)]
    for ax, g in zip(axes, groups):
        v = [float(r[args.penalty]) for r in ok if r[args.group] == g]
        inside = [x for x in v if lo <= x <= hi]
        ax.hist(inside, bins=bins, color="tab:blue")
        med = quantile(sorted(v), 0.5) if v else float("nan")
        ax.axvline(15, color="tab:red", ls="--", lw=1)
        ax.axvline(med, color="k", lw=1)
        ax.set_ylabel("runs")
        ax.set_title(f"{g}: {len(v)} converged runs, median {med:+.1f} %, {len(v) - len(inside)} outside the axis",
                     fontsize=9)
    axes[-1].set_xlabel(f"dipole-model penalty, {label} applied effort [%]\n(red dashed: the paper's ~15 %, black: median)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.results, f"penalty_hist_by_{args.group}.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for g in groups:
        sel = [r for r in ok if r[args.group] == g]
        ax.scatter([float(r["orbit.raan_deg"]) for r in sel], [float(r[args.penalty]) for r in sel], s=6, label=g)
    ax.axhline(15, color="tab:red", ls="--", lw=1, label="paper ~15 %")
    top = hi + 0.05 * (hi - lo)
    failed = [float(r["orbit.raan_deg"]) for r in rows if dipole_failed(r)]
    ax.scatter(failed, [top] * len(failed), marker="|", s=40, color="0.4", label="dipole loop not converged")
    ax.set_ylim(lo - 0.05 * (hi - lo), top + 0.04 * (hi - lo))
    ax.set_xlim(0, 360)
    ax.set_xlabel("RAAN [deg]")
    ax.set_ylabel(f"penalty {label} [%]")
    ax.set_title("dipole-model penalty vs RAAN (converged runs; axis = central 98 %)", fontsize=10)
    ax.legend(fontsize=8, markerscale=2, ncol=3)
    fig.tight_layout()
    fig.savefig(os.path.join(args.results, "penalty_vs_raan.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 3.5))
    fractions, lows, highs = [], [], []
    for g in groups:
        sim = [r for r in rows if r[args.group] == g and r["status"] != "error"]
        failed = [r for r in sim if dipole_failed(r)]
        p = len(failed) / len(sim) if sim else float("nan")
        a, b = wilson(len(failed), len(sim))
        fractions.append(p)
        lows.append(p - a)
        highs.append(b - p)
    ax.bar(groups, fractions, yerr=[lows, highs], capsize=4, color="tab:orange")
    for i, p in enumerate(fractions):
        ax.text(i, p + highs[i] + 0.01, f"{100 * p:.1f} %", ha="center", fontsize=8)
    ax.set_ylabel("dipole loop not converged")
    ax.set_title("non-convergence of the dipole loop (non-finite or final error > tolerance)\n"
                 "95 % Wilson intervals", fontsize=9)
    ax.set_ylim(0, min(1.0, max(f + h for f, h in zip(fractions, highs)) + 0.1))
    fig.tight_layout()
    fig.savefig(os.path.join(args.results, f"failure_by_{args.group}.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
