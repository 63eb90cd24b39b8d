"""The Python module's speed against its C++ comparators, in one command (docs/python.md "Speed").

  field:  magsim.field on 10⁶ geodetic points (degree 13, IGRF14) per point, against the C++ batch
          benchmark BM_FieldBatch/13 (bench/field_bench.cpp: FieldEcefBatch over ECEF points) per point.
  run:    magsim.run of the paper maneuver with logs off, against `magsim run
          configs/paper_maneuver.yaml --quiet` with logs off: the whole call against the whole process,
          and the run's own wall_time_s (summary.json) of each.
Repetitions are interleaved (C++, Python, C++, …) so that the machine's load affects both alike; the
numbers are medians. Times are CPU times of the computing thread or process (Google Benchmark's
per_point counter is CPU time too), which a shared machine's other work does not inflate as it
does wall-clock times; the runs' wall_time_s are wall-clock times measured inside C++. Usage (from the repository, after building magsim, magsim_bench and _magsim):
  PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py [--build build] [--repetitions 15]
"""
import argparse
import json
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
args = parser.parse_args()
build = pathlib.Path(args.build)
repo = pathlib.Path(__file__).resolve().parents[2]
config = repo / "configs" / "paper_maneuver.yaml"
logs_off = ["output.log_interval_s=0"]


def cpp_field_per_point_s():
    out = subprocess.run([str(build / "bench" / "magsim_bench"), "--benchmark_filter=^BM_FieldBatch/13$",
                          "--benchmark_format=json", "--benchmark_min_time=0.3"],
                         capture_output=True, text=True, check=True).stdout
    (row,) = json.loads(out)["benchmarks"]
    return row["per_point"]  # kIsRate | kInvert: seconds per point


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


python_field_per_point_s()  # warm-up: model file read, pages touched
python_run_s()
samples = {k: [] for k in ("cpp_field", "py_field", "cli_total", "cli_core", "py_total", "py_core")}
with tempfile.TemporaryDirectory() as tmp:
    for _ in range(args.repetitions):
        samples["cpp_field"].append(cpp_field_per_point_s())
        samples["py_field"].append(python_field_per_point_s())
        total, core = cli_run_s(tmp)
        samples["cli_total"].append(total)
        samples["cli_core"].append(core)
        total, core = python_run_s()
        samples["py_total"].append(total)
        samples["py_core"].append(core)
m = {k: statistics.median(v) for k, v in samples.items()}
print(f"medians of {args.repetitions} interleaved repetitions")
print(f"field per point, CPU: C++ BM_FieldBatch/13 {m['cpp_field'] * 1e9:.1f} ns, magsim.field ({n} points) "
      f"{m['py_field'] * 1e9:.1f} ns, ratio {m['py_field'] / m['cpp_field']:.3f}")
print(f"paper maneuver, logs off, CPU: CLI process {m['cli_total'] * 1e3:.2f} ms, magsim.run call {m['py_total'] * 1e3:.2f} ms, "
      f"ratio {m['py_total'] / m['cli_total']:.3f}")
print(f"  run core (wall_time_s): CLI {m['cli_core'] * 1e3:.2f} ms, magsim.run {m['py_core'] * 1e3:.2f} ms, "
      f"ratio {m['py_core'] / m['cli_core']:.3f}")
