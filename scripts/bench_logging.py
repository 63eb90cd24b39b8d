#!/usr/bin/env python3
"""Measures the cost of the 1 Hz CSV logs of the paper maneuver and prints a Markdown table.

Runs magsim_bench's BM_PaperManeuver/0 (logging off), /1 (logs into a new directory) and /2 (logs
replacing the previous run's) with randomly interleaved repetitions, in several rounds, and reports
the median wall time of each and the overhead of /1 and /2 against /0, per round and over all
repetitions. Rounds show how much the machine's load moved the numbers.
Usage: scripts/bench_logging.py [path/to/magsim_bench] [repetitions per round] [rounds]
"""
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bench", "magsim_bench")
REPS = int(sys.argv[2]) if len(sys.argv) > 2 else 15
ROUNDS = int(sys.argv[3]) if len(sys.argv) > 3 else 3


def one_round():
    out = subprocess.run([BENCH, "--benchmark_filter=BM_PaperManeuver/[012]/", "--benchmark_format=json",
                          f"--benchmark_repetitions={REPS}", "--benchmark_enable_random_interleaving=true"],
                         check=True, capture_output=True, text=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") == "iteration":
            times.setdefault(int(b["run_name"].split("/")[1]), []).append(b["real_time"])
    return times


def row(label, times):
    m = {k: statistics.median(v) for k, v in times.items()}
    return (f"| {label} | {m[0]:.1f} | {m[1]:.1f} | {100 * (m[1] / m[0] - 1):+.1f} % | {m[2]:.1f} | "
            f"{100 * (m[2] / m[0] - 1):+.1f} % |")


print("| round | logging off [ms] | 1 Hz logs, new directory [ms] | overhead | replacing old logs [ms] | overhead |")
print("|---|---|---|---|---|---|")
everything = {}
for r in range(ROUNDS):
    times = one_round()
    for k, v in times.items():
        everything.setdefault(k, []).extend(v)
    print(row(str(r + 1), times), flush=True)
print(row("all", everything))
print(f"\nmedian wall times of {REPS} randomly interleaved repetitions per round")
