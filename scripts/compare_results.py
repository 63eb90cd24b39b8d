#!/usr/bin/python3
"""The comparisons of scripts/check_results.sh (see its header); prints each difference, exits 1 on any.

  compare_results.py whole  COMMITTED_DIR NEW_DIR      every CSV/JSON file of both directories
  compare_results.py prefix COMMITTED_DIR NEW_DIR N    the first N runs.csv rows (by index)
  compare_results.py readme README.md RUN_STDOUT MC_ORBITS_RUNS_CSV
                                                       the README's paper-maneuver table and its
                                                       mc_orbits table and sentence
"""
import csv
import io
import json
import math
import os
import re
import sys

from plot_mc import quantile  # type-7, as summary.json (this script's directory is on the path)

VOLATILE = {"wall_time_s", "magsim_version"}
TIMING = re.compile(r".*ns_per_eval$")       # degree_cost measures evaluation times
ABSOLUTE = re.compile(r"^/.*/(data/[^/]+/[^/]+)$")  # a model file's path: keep data/<dir>/<file>
NOT_RESULTS = {"journal.txt"}                 # completion order of the threads


def normalise(x):
    if isinstance(x, dict):
        return {k: normalise(v) for k, v in x.items() if k not in VOLATILE and not TIMING.match(k)}
    if isinstance(x, list):
        return [normalise(v) for v in x]
    if isinstance(x, str):
        m = ABSOLUTE.match(x)
        return m.group(1) if m else x
    return x


def csv_rows(data):
    rows = list(csv.reader(io.StringIO(data.decode())))
    if rows and any(TIMING.match(h) for h in rows[0]):
        keep = [i for i, h in enumerate(rows[0]) if not TIMING.match(h)]
        rows = [[r[i] for i in keep if i < len(r)] for r in rows]
    return rows


def result_files(top):
    return {n for n in os.listdir(top) if os.path.isfile(os.path.join(top, n))
            and n not in NOT_RESULTS and n.endswith((".csv", ".json"))}


def first_difference(a_rows, b_rows):
    for i, (a, b) in enumerate(zip(a_rows, b_rows)):
        if a != b:
            header = a_rows[0] if a_rows else []
            cols = [header[j] if j < len(header) else str(j) for j in range(max(len(a), len(b)))
                    if j >= len(a) or j >= len(b) or a[j] != b[j]]
            return f"row {i + 1}, columns {', '.join(cols[:4])}"
    return f"{len(a_rows)} vs {len(b_rows)} rows"


def whole(committed, new):
    bad = 0
    old_files, new_files = result_files(committed), result_files(new)
    for f in sorted(old_files - new_files):
        print(f"differs: {committed}{f} is not produced any more"); bad += 1
    for f in sorted(new_files - old_files):
        print(f"differs: {committed}{f} is produced but not committed"); bad += 1
    for f in sorted(old_files & new_files):
        a = open(os.path.join(committed, f), "rb").read()
        b = open(os.path.join(new, f), "rb").read()
        if f.endswith(".json"):
            if normalise(json.loads(a)) != normalise(json.loads(b)):
                print(f"differs: {os.path.join(committed, f)}"); bad += 1
        elif csv_rows(a) != csv_rows(b):
            ra, rb = csv_rows(a), csv_rows(b)
            print(f"differs: {os.path.join(committed, f)} ({first_difference(ra, rb)})"); bad += 1
    print(f"check_results: {committed}: {len(old_files | new_files) - bad} files identical, {bad} differences")
    return bad


def prefix(committed, new, n):
    def by_index(path):
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            return header, {int(r[0]): r for r in reader}
    old_header, old = by_index(os.path.join(committed, "runs.csv"))
    new_header, fresh = by_index(os.path.join(new, "runs.csv"))
    if old_header != new_header:
        print(f"differs: {committed}runs.csv header"); return 1
    differ = [i for i in range(n) if old.get(i) != fresh.get(i)]
    for i in differ[:5]:
        print(f"differs: {committed}runs.csv run {i} ({first_difference([old_header, old.get(i, [])], [old_header, fresh.get(i, [])])})")
    print(f"check_results: {committed}runs.csv: {n - len(differ)} of the first {n} runs identical")
    return 1 if differ else 0


def close_to_printed(value, printed):
    """value agrees with `printed` (a number as the README writes it, − for minus) to its last digit."""
    text = printed.replace("−", "-").replace("+", "")
    decimals = len(text.split(".")[1]) if "." in text else 0
    return abs(value - float(text)) <= 0.5 * 10 ** -decimals + 1e-9


def readme(readme_path, stdout_path, runs_path):
    text = open(readme_path, encoding="utf-8").read()
    run = open(stdout_path, encoding="utf-8").read().splitlines()
    bad = 0
    # The effort table and the penalty line, as the run prints them.
    wanted = [line for line in run if re.match(r"^(loop|ideal|dipole|igrf) ", line) or line.startswith("penalty of")]
    for line in wanted:
        if line not in text.splitlines():
            print(f"differs: {readme_path}: the paper maneuver prints\n  {line}\nwhich the README does not show")
            bad += 1
    # The mc_orbits table: per inclination, non-convergence of dipole and igrf and the median penalty.
    with open(runs_path, newline="") as f:
        rows = list(csv.DictReader(f))

    def ok(r, loop):
        return r[f"{loop}_status"] == "ok" and r[f"{loop}_converged"] == "1"

    names = {"sso": "sun-synchronous", "i75": "75°", "i60": "60°", "i45": "45°", "i30": "30°"}
    checked = 0
    for label, shown in names.items():
        m = re.search(rf"^\| {re.escape(shown)} \| ([0-9.]+) % \| ([0-9.]+) % \| ([+−-][0-9.]+) % \((\d+)\) \|$", text, re.M)
        if not m:
            print(f"differs: {readme_path}: no mc_orbits table row for {shown}"); bad += 1
            continue
        sel = [r for r in rows if r["inclination"] == label and r["status"] != "error"]
        both = sorted(float(r["penalty_roll_yaw_pct"]) for r in sel if ok(r, "dipole") and ok(r, "igrf")
                      and r["penalty_roll_yaw_pct"] not in ("", "nan"))
        dipole_failed = 100 * sum(not ok(r, "dipole") for r in sel) / len(sel)
        igrf_failed = 100 * sum(not ok(r, "igrf") for r in sel) / len(sel)
        median = quantile(both, 0.5) if both else math.nan
        truth = [(dipole_failed, m.group(1)), (igrf_failed, m.group(2)), (median, m.group(3))]
        if not all(close_to_printed(v, p) for v, p in truth) or int(m.group(4)) != len(both):
            print(f"differs: {readme_path}: mc_orbits {shown}: runs.csv gives {dipole_failed:.1f} %, {igrf_failed:.1f} %, "
                  f"{median:+.1f} % ({len(both)}); the README says {m.group(0)}")
            bad += 1
        checked += 1
    both = sorted(float(r["penalty_roll_yaw_pct"]) for r in rows if r["status"] != "error" and ok(r, "dipole")
                  and ok(r, "igrf") and r["penalty_roll_yaw_pct"] not in ("", "nan"))
    m = re.search(r"median penalty is ([+−-][0-9.]+) %, the interquartile range\s+([+−-][0-9.]+) … ([+−-][0-9.]+) %, "
                  r"and in (\d+) % of them", text)
    if not m or not both:
        print(f"differs: {readme_path}: no mc_orbits median/IQR sentence"); bad += 1
    else:
        less = 100 * sum(v < 0 for v in both) / len(both)
        truth = [(quantile(both, 0.5), m.group(1)), (quantile(both, 0.25), m.group(2)), (quantile(both, 0.75), m.group(3)),
                 (less, m.group(4))]
        if not all(close_to_printed(v, p) for v, p in truth):
            print(f"differs: {readme_path}: mc_orbits median/IQR/less: runs.csv gives "
                  + ", ".join(f"{v:+.2f}" for v, _ in truth) + f"; the README says {m.group(0)}")
            bad += 1
    print(f"check_results: {readme_path}: {len(wanted)} lines of the effort table, {checked} mc_orbits rows and the "
          f"median sentence checked, {bad} differences")
    return bad


def main(argv):
    if len(argv) == 3 and argv[0] == "whole":
        return 1 if whole(argv[1], argv[2]) else 0
    if len(argv) == 4 and argv[0] == "prefix":
        return prefix(argv[1], argv[2], int(argv[3]))
    if len(argv) == 4 and argv[0] == "whole":  # check_results.sh passes the prefix length to both kinds
        return 1 if whole(argv[1], argv[2]) else 0
    if len(argv) == 4 and argv[0] == "readme":
        return 1 if readme(argv[1], argv[2], argv[3]) else 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
