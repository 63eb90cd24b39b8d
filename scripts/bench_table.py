#!/usr/bin/env python3
"""Runs magsim_bench's field benchmarks and prints the Markdown table of the README: median CPU time
per evaluation of magsim (single point and batch) and of GeographicLib, and their ratios, for each
degree. Repetitions are randomly interleaved so a change of machine load hits both sides alike.
Usage: scripts/bench_table.py [path/to/magsim_bench] [repetitions]
"""
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bench", "magsim_bench")
REPS = int(sys.argv[2]) if len(sys.argv) > 2 else 9

out = subprocess.run([BENCH, "--benchmark_filter=BM_(Field|GeographicLib|FieldBatch)/", "--benchmark_format=json",
                      f"--benchmark_repetitions={REPS}", "--benchmark_enable_random_interleaving=true",
                      "--benchmark_min_time=0.2"], check=True, capture_output=True, text=True).stdout
samples = {}
for b in json.loads(out)["benchmarks"]:
    if b.get("run_type") != "iteration":
        continue
    name, degree = b["run_name"].split("/")
    ns = b["cpu_time"] if name != "BM_FieldBatch" else b["cpu_time"] / 1024.0  # 1024 points per call
    samples.setdefault((name, int(degree)), []).append(ns)

print(f"| degree | magsim single [ns] | GeographicLib [ns] | ratio single | magsim batch [ns/point] | ratio batch |")
print("|---|---|---|---|---|---|")
for degree in sorted({d for _, d in samples}):
    f = statistics.median(samples[("BM_Field", degree)])
    g = statistics.median(samples[("BM_GeographicLib", degree)])
    b = statistics.median(samples[("BM_FieldBatch", degree)])
    print(f"| {degree} | {f:.1f} | {g:.1f} | {f / g:.3f} | {b:.1f} | {b / g:.3f} |")
print(f"\nmedians of {REPS} randomly interleaved repetitions (CPU time)")
