#!/usr/bin/env python3
"""Runs magsim_bench's control-law benchmarks (bench/laws_bench.cpp) and prints a Markdown table of the
median CPU time per call of each law and its ratio to the paper's PD law (BM_LawsPdAttitudeLaw),
measured in the same process. Repetitions are randomly interleaved so that a change of machine load
hits every benchmark alike.
Usage: scripts/laws_bench_table.py [path/to/magsim_bench] [repetitions]
"""
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bench", "magsim_bench")
REPS = int(sys.argv[2]) if len(sys.argv) > 2 else 9
COMPARATOR = "BM_LawsPdAttitudeLaw"

out = subprocess.run([BENCH, "--benchmark_filter=BM_Laws", "--benchmark_format=json",
                      f"--benchmark_repetitions={REPS}", "--benchmark_enable_random_interleaving=true",
                      "--benchmark_min_time=0.2"], check=True, capture_output=True, text=True).stdout
samples = {}
for b in json.loads(out)["benchmarks"]:
    if b.get("run_type") == "iteration":
        samples.setdefault(b["run_name"], []).append(b["cpu_time"])

reference = statistics.median(samples[COMPARATOR])
print("| law | median [ns/call] | ratio to the paper's PD law |")
print("|---|---|---|")
for name, times in sorted(samples.items(), key=lambda item: (item[0] != COMPARATOR, item[0])):
    m = statistics.median(times)
    print(f"| {name[len('BM_Laws'):]} | {m:.1f} | {m / reference:.2f} |")
print(f"\nmedians of {REPS} randomly interleaved repetitions (CPU time), comparator {COMPARATOR}")
