"""The Python module's speed against its C++ comparators, in one command (docs/python.md "Speed").

  field:  magsim.field on 10⁶ geodetic points (degree 13, IGRF14) per point, against two C++
          benchmarks per point (bench/field_bench.cpp, run in one process): BM_FieldBatch/13, the batch
          evaluator alone over 1024 ECEF points, and BM_FieldGeodeticNed/13, the same work as
          magsim.field (10⁶ geodetic points → ECEF → batch → NED in nT, a new output array) without
          the input checks and the Python layer: the like-for-like ratio.
  run:    magsim.run of the paper maneuver with logs off, against `magsim run
          configs/paper_maneuver.yaml --quiet` with logs off: the whole call against the whole process,
          and the run's own wall_time_s (summary.json) of each.
Repetitions are interleaved (C++, Python, C++, …) so that the machine's load affects both alike; the
numbers are medians. Times are CPU times of the computing thread or process (Google Benchmark's
per_point counter is CPU time too), which a shared machine's other work does not inflate as it
does wall-clock times; the runs' wall_time_s are wall-clock times measured inside C++. Usage (from the repository, after building magsim, magsim_bench and _magsim):
  PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py [--build build] [--repetitions 15] [--field-only]
"""
import argparse
import json
import os
import pathlib
import resource
import statistics
import subprocess
import tempfile
import time

import numpy as np

import magsim

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--build", default="build", help="build directory (sim/magsim, bench/magsim_bench)")
parser.add_argument("--repetitions", type=int, default=15)
parser.add_argument("--points", type=int, default=1_000_000)
parser.add_argument("--field-only", action="store_true", help="only the field comparison (not the paper maneuver)")
args = parser.parse_args()
build = pathlib.Path(args.build)
repo = pathlib.Path(__file__).resolve().parents[2]
config = repo / "configs" / "paper_maneuver.yaml"
logs_off = ["output.log_interval_s=0"]


def cpp_field_per_point_s():
    """(BM_FieldBatch/13, BM_FieldGeodeticNed/13) CPU seconds per point, from one benchmark process."""
    out = subprocess.run([str(build / "bench" / "magsim_bench"),
                          "--benchmark_filter=^(BM_FieldBatch|BM_FieldGeodeticNed)/13$",
                          "--benchmark_format=json", "--benchmark_min_time=0.3"],
                         capture_output=True, text=True, check=True).stdout
    per_point = {row["name"]: row["per_point"] for row in json.loads(out)["benchmarks"]}  # kIsRate | kInvert
    return per_point["BM_FieldBatch/13"], per_point["BM_FieldGeodeticNed/13"]


rng = np.random.default_rng(1)
n = args.points
lat, lon = rng.uniform(-90, 90, n), rng.uniform(-180, 180, n)
alt = rng.uniform(300, 1000, n)


def python_field_per_point_s():
    start = time.process_time()
    magsim.field("IGRF14", 2026.0, lat, lon, alt)
    return (time.process_time() - start) / n


def children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def cli_run_s(directory):
    start = children_cpu_s()
    subprocess.run([str(build / "sim" / "magsim"), "run", str(config), "--quiet", "--output", directory,
                    "--set", logs_off[0]], check=True)
    elapsed = children_cpu_s() - start
    return elapsed, json.loads((pathlib.Path(directory) / "summary.json").read_text())["wall_time_s"]


def python_run_s():
    start = time.process_time()
    result = magsim.run(config, set=logs_off)
    return time.process_time() - start, result.summary["wall_time_s"]


load_before = " ".join(f"{x:.2f}" for x in os.getloadavg())
python_field_per_point_s()  # warm-up: model file read, pages touched
if not args.field_only:
    python_run_s()
samples = {k: [] for k in ("cpp_field", "cpp_geodetic", "py_field", "cli_total", "cli_core", "py_total", "py_core")}
with tempfile.TemporaryDirectory() as tmp:
    for _ in range(args.repetitions):
        batch, geodetic = cpp_field_per_point_s()
        samples["cpp_field"].append(batch)
        samples["cpp_geodetic"].append(geodetic)
        samples["py_field"].append(python_field_per_point_s())
        if args.field_only:
            continue
        total, core = cli_run_s(tmp)
        samples["cli_total"].append(total)
        samples["cli_core"].append(core)
        total, core = python_run_s()
        samples["py_total"].append(total)
        samples["py_core"].append(core)
m = {k: statistics.median(v) for k, v in samples.items() if v}
print(f"medians of {args.repetitions} interleaved repetitions; load average before/after: {load_before} / "
      f"{' '.join(f'{x:.2f}' for x in os.getloadavg())} on {os.cpu_count()} CPUs")
print(f"field per point, CPU: C++ BM_FieldBatch/13 {m['cpp_field'] * 1e9:.1f} ns, C++ BM_FieldGeodeticNed/13 "
      f"{m['cpp_geodetic'] * 1e9:.1f} ns, magsim.field ({n} points) {m['py_field'] * 1e9:.1f} ns")
print(f"  ratio magsim.field / BM_FieldBatch/13 {m['py_field'] / m['cpp_field']:.3f}, "
      f"magsim.field / BM_FieldGeodeticNed/13 (like for like) {m['py_field'] / m['cpp_geodetic']:.3f}, "
      f"BM_FieldGeodeticNed/13 / BM_FieldBatch/13 {m['cpp_geodetic'] / m['cpp_field']:.3f}")
ratios = [p / c for p, c in zip(samples["py_field"], samples["cpp_field"])]
print(f"  per repetition magsim.field / BM_FieldBatch/13: median {statistics.median(ratios):.3f}, "
      f"min {min(ratios):.3f}, max {max(ratios):.3f}")
if args.field_only:
    raise SystemExit(0)
print(f"paper maneuver, logs off, CPU: CLI process {m['cli_total'] * 1e3:.2f} ms, magsim.run call {m['py_total'] * 1e3:.2f} ms, "
      f"ratio {m['py_total'] / m['cli_total']:.3f}")
print(f"  run core (wall_time_s): CLI {m['cli_core'] * 1e3:.2f} ms, magsim.run {m['py_core'] * 1e3:.2f} ms, "
      f"ratio {m['py_core'] / m['cli_core']:.3f}")
