#!/usr/bin/python3
"""Plots of a `magsim mc` campaign, grouped by one column of runs.csv.

usage: scripts/plot_mc.py [RESULTS_DIR] [--group COLUMN] [--penalty COLUMN]
Reads RESULTS_DIR/runs.csv (default results/mc_orbits) and, when present, summary.json. The loops
are found from the columns (`<loop>_status`), never from their names, and so are the penalty
columns (`penalty_*_pct` or `<loop>_penalty_*_pct`). The default group is the campaign's first
choice/grid column (summary.json `campaign.group_columns`), else the whole campaign is one group.
A group column with more than MAX_GROUPS distinct values is binned: numbers and ISO dates into
MAX_GROUPS equal-width bins, text into the most frequent values and "other". Writes next to runs.csv
  penalty_hist_by_<group>.png   histogram of the penalty column per group, over the runs whose loops
                                of that penalty both ended ok and converged
  penalty_vs_<x>.png            the same penalties against RAAN (orbit.raan_deg) when the campaign
                                disperses it, else against the run index
  failure_by_<group>.png        per loop, the fraction of simulated runs that did not converge (status
                                not ok, or not converged), with 95 % Wilson bounds
Figures have a fixed, capped size. Exit status 2 with a message naming the file on bad input.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MAX_GROUPS = 8
DPI = 110
MAX_WIDTH_IN = 12.0
MAX_HEIGHT_IN = 12.0


def fail(message):
    print("plot_mc.py: error: " + message, file=sys.stderr)
    sys.exit(2)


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


def number(cell):
    """A float, or None for an empty, non-numeric or non-finite cell."""
    try:
        v = float(cell)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


DATE = re.compile(r"^(\d{4})-(\d{2})-(\d{2})")


def as_year(cell):
    """An ISO date's decimal year (day resolution), or None."""
    m = DATE.match(cell)
    if not m:
        return None
    year, month, day = (int(g) for g in m.groups())
    return year + ((month - 1) * 30.44 + day - 1) / 365.25


def group_labels(rows, column):
    """A group label per row: the cell itself when there are at most MAX_GROUPS values, else a bin."""
    cells = [r[column] for r in rows]
    distinct = list(dict.fromkeys(cells))
    if len(distinct) <= MAX_GROUPS:
        return cells, distinct
    for convert, unit in ((number, ""), (as_year, " (year)")):
        values = [convert(c) for c in cells]
        if all(v is not None for v in values):
            lo, hi = min(values), max(values)
            width = (hi - lo) / MAX_GROUPS or 1.0
            digits = ".2f" if unit else ".4g"
            names = [f"{lo + i * width:{digits}}–{lo + (i + 1) * width:{digits}}{unit}" for i in range(MAX_GROUPS)]
            return [names[min(int((v - lo) / width), MAX_GROUPS - 1)] for v in values], names
    counts = {c: cells.count(c) for c in distinct}
    kept = sorted(distinct, key=lambda c: -counts[c])[:MAX_GROUPS - 1]
    labels = [c if c in kept else "other" for c in cells]
    return labels, kept + ["other"]


def penalty_loops(column, loops, reference):
    """(loop, reference) a penalty column compares: `<loop>_penalty_…` names its loop; the plain
    `penalty_…` columns compare the dipole loop with the igrf reference."""
    for loop in loops:
        if column.startswith(loop + "_penalty_"):
            return loop, reference
    return "dipole", "igrf"


def save(fig, path):
    width, height = fig.get_size_inches()
    fig.set_size_inches(min(width, MAX_WIDTH_IN), min(height, MAX_HEIGHT_IN))
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print("wrote", path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results", nargs="?", default="results/mc_orbits")
    ap.add_argument("--group", default=None, help="runs.csv column to group by")
    ap.add_argument("--penalty", default=None, help="penalty column (default: the first roll+yaw one)")
    args = ap.parse_args()

    path = os.path.join(args.results, "runs.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows:
        fail(f"{path}: no runs")
    header = list(rows[0].keys())
    summary = {}
    try:
        with open(os.path.join(args.results, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, json.JSONDecodeError):
        pass  # runs.csv alone is enough; summary.json only names the group columns
    campaign = summary.get("campaign", {}) if isinstance(summary, dict) else {}
    loops = [c[: -len("_status")] for c in header if c.endswith("_status")]
    if not loops:
        fail(f"{path}: no <loop>_status column (not a magsim mc runs.csv)")
    penalties = [c for c in header if re.fullmatch(r"(.+_)?penalty_.+_pct", c)]
    group = args.group or next(iter(campaign.get("group_columns", [])), None)
    if group is not None and group not in header:
        fail(f"{path}: no column {group} (columns: {', '.join(header[:12])}…)")
    labels, groups = group_labels(rows, group) if group else (["all runs"] * len(rows), ["all runs"])
    tag = re.sub(r"[^A-Za-z0-9_.-]", "_", group or "all")

    def simulated(r):
        return r.get("status", "ok") != "error"

    def converged(r, loop):
        return r.get(f"{loop}_status") == "ok" and r.get(f"{loop}_converged") == "1"

    # Failure fractions per loop and group: every campaign has these.
    fig, ax = plt.subplots(figsize=(min(MAX_WIDTH_IN, max(6.0, 2 + 0.6 * len(groups) * len(loops))), 4.2))
    width = 0.8 / len(loops)
    for j, loop in enumerate(loops):
        fractions, lows, highs = [], [], []
        for g in groups:
            sim = [r for r, lab in zip(rows, labels) if lab == g and simulated(r)]
            failed = sum(1 for r in sim if not converged(r, loop))
            p = failed / len(sim) if sim else 0.0
            a, b = wilson(failed, len(sim))
            fractions.append(p)
            lows.append(max(p - a, 0.0))
            highs.append(max(b - p, 0.0))
        xs = [i + (j - (len(loops) - 1) / 2) * width for i in range(len(groups))]
        ax.bar(xs, fractions, width, yerr=[lows, highs], capsize=3, label=loop)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(groups, fontsize=8, rotation=20 if len(groups) > 4 else 0)
    ax.set_ylabel("not converged")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=8, ncol=min(len(loops), 4))
    ax.set_title(f"runs not converged per loop (status not ok or final error above tolerance), by {group or 'campaign'}\n"
                 "95 % Wilson intervals", fontsize=9)
    save(fig, os.path.join(args.results, f"failure_by_{tag}.png"))

    if not penalties:
        print("plot_mc.py: no penalty column in runs.csv: no penalty plots")
        return
    penalty = args.penalty or next((c for c in penalties if c.endswith("roll_yaw_pct")), penalties[0])
    if penalty not in header:
        fail(f"{path}: no column {penalty} (penalty columns: {', '.join(penalties)})")
    loop, reference = penalty_loops(penalty, loops, campaign.get("penalty_reference", "igrf"))
    both = [lp for lp in (loop, reference) if lp in loops]
    ok = [(r, lab) for r, lab in zip(rows, labels)
          if all(converged(r, lp) for lp in both) and number(r[penalty]) is not None]
    label = penalty.replace("_pct", "").replace("_", " ")
    if not ok:
        print(f"plot_mc.py: no run with a finite {penalty} and both loops converged: no penalty plots")
        return
    values = sorted(number(r[penalty]) for r, _ in ok)
    # Shared axis over the central 98 % so one diverging run does not squash the plot.
    lo, hi = quantile(values, 0.01), quantile(values, 0.99)
    if hi <= lo:
        lo, hi = lo - 1.0, hi + 1.0
    bins = [lo + (hi - lo) * i / 40 for i in range(41)]
    fig, axes = plt.subplots(len(groups), 1, figsize=(7, min(MAX_HEIGHT_IN, 1.2 + 1.5 * len(groups))), sharex=True,
                             squeeze=False)
    for ax, g in zip(axes[:, 0], groups):
        v = [number(r[penalty]) for r, lab in ok if lab == g]
        inside = [x for x in v if lo <= x <= hi]
        ax.hist(inside, bins=bins, color="tab:blue")
        ax.axvline(15, color="tab:red", ls="--", lw=1)
        if v:
            ax.axvline(quantile(sorted(v), 0.5), color="k", lw=1)
        median = f"median {quantile(sorted(v), 0.5):+.1f} %" if v else "no run"
        ax.set_ylabel("runs", fontsize=8)
        ax.set_title(f"{g}: {len(v)} runs, {median}, {len(v) - len(inside)} outside the axis", fontsize=8)
    axes[-1, 0].set_xlabel(f"{label} [%] ({loop} vs {reference}; runs where both converged)\n"
                           "red dashed: the paper's ~15 %, black: median", fontsize=8)
    save(fig, os.path.join(args.results, f"penalty_hist_by_{tag}.png"))

    x_column = "orbit.raan_deg" if "orbit.raan_deg" in header else "index"
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for g in groups:
        sel = [r for r, lab in ok if lab == g]
        ax.scatter([number(r[x_column]) for r in sel], [number(r[penalty]) for r in sel], s=6, label=g)
    ax.axhline(15, color="tab:red", ls="--", lw=1, label="paper ~15 %")
    top = hi + 0.05 * (hi - lo)
    failed = [number(r[x_column]) for r in rows if simulated(r) and loop in loops and not converged(r, loop)]
    ax.scatter(failed, [top] * len(failed), marker="|", s=40, color="0.4", label=f"{loop} not converged")
    ax.set_ylim(lo - 0.05 * (hi - lo), top + 0.04 * (hi - lo))
    if x_column == "orbit.raan_deg":
        ax.set_xlim(0, 360)
    ax.set_xlabel("RAAN [deg]" if x_column == "orbit.raan_deg" else "run index")
    ax.set_ylabel(f"{label} [%]")
    ax.set_title(f"{label} (runs where both loops converged; axis = central 98 %)", fontsize=10)
    ax.legend(fontsize=8, markerscale=2, ncol=3)
    save(fig, os.path.join(args.results, f"penalty_vs_{'raan' if x_column == 'orbit.raan_deg' else 'index'}.png"))


if __name__ == "__main__":
    main()
