"""The Python module's speed against its C++ comparators, in one command (docs/python.md "Speed").

  field:  magsim.field on 10⁶ geodetic points (degree 13, IGRF14) per point, against the C++ work of
          two benchmarks of bench/field_bench.cpp, run in this same process by the benchmark-only
          module _magsim_bench (bench/python; the same set-up and loop body, bench/field_bench_work.hpp):
          BM_FieldBatch/13, the batch evaluator alone over 1024 ECEF points (the speed requirement's
          comparator), and BM_FieldGeodeticNed/13, the same work as magsim.field (geodetic points →
          ECEF → batch → NED in nT, a new output array) without the input checks and the Python layer.
          R rounds, each: the batch comparator for about the CPU time of one magsim.field call, the
          magsim.field call, the like-for-like comparator on as many points; the order reverses every
          round. The headline is the median of the per-round ratios (paired a fraction of a second
          apart, where the shared machine's speed changes at sub-second scale), with their quartiles.
          Then, as a cross-check, the named benchmarks themselves (magsim_bench in a subprocess).
  run:    magsim.run of the paper maneuver with logs off, against `magsim run
          configs/paper_maneuver.yaml --quiet` with logs off: the whole call against the whole process,
          and the run's own wall_time_s (summary.json) of each.
Times are CPU times of the computing thread (the field: clock_gettime CLOCK_THREAD_CPUTIME_ID on both
sides, Google Benchmark's CPU time too) or process (the run), which a shared machine's other work does
not inflate as it does wall-clock times; the runs' wall_time_s are wall-clock times measured inside
C++. Usage (from the repository, after building magsim, magsim_bench, _magsim and _magsim_bench):
  PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py [--build build] [--repetitions 41] [--field-only]
"""
import argparse
import json
import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import magsim

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--build", default="build",
                    help="build directory (sim/magsim, bench/magsim_bench, bench/python/_magsim_bench)")
parser.add_argument("--repetitions", type=int, default=41,
                    help="field rounds, and repetitions of the run comparison (at least 2)")
parser.add_argument("--points", type=int, default=1_000_000, help="points of each magsim.field call")
parser.add_argument("--field-only", action="store_true", help="only the field comparison (not the paper maneuver)")
args = parser.parse_args()
if args.repetitions < 2 or args.points < 1:
    parser.error("--repetitions must be at least 2 and --points at least 1")
build = pathlib.Path(args.build)
repo = pathlib.Path(__file__).resolve().parents[2]
config = repo / "configs" / "paper_maneuver.yaml"
logs_off = ["output.log_interval_s=0"]
DEGREE = 13

sys.path.insert(0, str(build / "bench" / "python"))
try:
    import _magsim_bench
except ImportError as e:
    raise SystemExit(f"bench_python.py: {e}; build the target _magsim_bench (it is built with the benchmarks "
                     f"and the Python module) into {build}") from None


def load():
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def fmt(x):
    return f"{x:.3f}"


def spread(values):
    """median, IQR (first–third quartile), min, max of `values`, formatted."""
    q1, q2, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return f"median {fmt(q2)}, IQR {fmt(q1)}–{fmt(q3)}, min {fmt(min(values))}, max {fmt(max(values))}"


# --- field -------------------------------------------------------------------------------------------
rng = np.random.default_rng(1)
n = args.points
lat, lon = rng.uniform(-90, 90, n), rng.uniform(-180, 180, n)
alt = rng.uniform(300, 1000, n)


def python_field_per_point_s():
    start = time.thread_time()
    magsim.field("IGRF14", 2026.0, lat, lon, alt, degree=DEGREE)
    return (time.thread_time() - start) / n


def cpp_benchmarks_per_point_s(repetitions):
    """Medians over `repetitions` of (BM_FieldBatch/13, BM_FieldGeodeticNed/13) per_point [s], from one
    magsim_bench process (per_point is kIsRate | kInvert of CPU time)."""
    out = subprocess.run([str(build / "bench" / "magsim_bench"),
                          f"--benchmark_filter=^(BM_FieldBatch|BM_FieldGeodeticNed)/{DEGREE}$",
                          "--benchmark_format=json", "--benchmark_min_time=0.3",
                          f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true"],
                         capture_output=True, text=True, check=True).stdout
    median = {row["run_name"]: row["per_point"] for row in json.loads(out)["benchmarks"]
              if row.get("aggregate_name") == "median"}
    return median[f"BM_FieldBatch/{DEGREE}"], median[f"BM_FieldGeodeticNed/{DEGREE}"]


load_before = load()
batch = _magsim_bench.FieldBatch(DEGREE)
geodetic = _magsim_bench.GeodeticNed(DEGREE, n)
# Warm-up (model files read, pages touched), then the batch passes that take about one magsim.field
# call's CPU time (at least one pass).
python_field_per_point_s()
geodetic.run(1)
batch.run(max(1, 2_000_000 // batch.points_per_pass))
py_call_s = python_field_per_point_s() * n
batch_pass_s = batch.run(max(1, 1_000_000 // batch.points_per_pass)) * batch.points_per_pass
passes = max(1, round(py_call_s / batch_pass_s))

rounds = {"batch": [], "py": [], "geodetic": []}
for r in range(args.repetitions):
    # Even rounds: batch, magsim.field, like for like; odd rounds the reverse, so that each comparator
    # comes as often just before magsim.field as just after it.
    order = ("batch", "py", "geodetic") if r % 2 == 0 else ("geodetic", "py", "batch")
    for which in order:
        if which == "batch":
            rounds["batch"].append(batch.run(passes))
        elif which == "geodetic":
            rounds["geodetic"].append(geodetic.run(1))
        else:
            rounds["py"].append(python_field_per_point_s())
load_after = load()
gb_batch, gb_geodetic = cpp_benchmarks_per_point_s(min(5, args.repetitions))

m = {k: statistics.median(v) for k, v in rounds.items()}
paired = [p / c for p, c in zip(rounds["py"], rounds["batch"])]
paired_like = [p / c for p, c in zip(rounds["py"], rounds["geodetic"])]
paired_cpp = [g / c for g, c in zip(rounds["geodetic"], rounds["batch"])]
print(f"field, IGRF14 degree {DEGREE}: {args.repetitions} rounds in one process "
      f"({passes} passes of the batch's 1024 points ≈ one magsim.field call of {n} points); "
      f"load average before/after: {load_before} / {load_after} on {os.cpu_count()} CPUs")
print(f"  CPU per point, medians: in-process BM_FieldBatch/13 {m['batch'] * 1e9:.1f} ns, in-process "
      f"BM_FieldGeodeticNed/13 {m['geodetic'] * 1e9:.1f} ns, magsim.field {m['py'] * 1e9:.1f} ns")
print(f"  paired ratio magsim.field / in-process BM_FieldBatch/13: {spread(paired)}; "
      f"ratio of medians {fmt(m['py'] / m['batch'])}")
print(f"  paired ratio magsim.field / in-process BM_FieldGeodeticNed/13 (like for like): {spread(paired_like)}")
print(f"  paired ratio in-process BM_FieldGeodeticNed/13 / BM_FieldBatch/13: {spread(paired_cpp)}")
print(f"  cross-check, magsim_bench in a subprocess afterwards (medians of {min(5, args.repetitions)} repetitions, "
      f"10⁶ points for the geodetic one): BM_FieldBatch/13 {gb_batch * 1e9:.1f} ns, BM_FieldGeodeticNed/13 "
      f"{gb_geodetic * 1e9:.1f} ns; in-process / subprocess medians {fmt(m['batch'] / gb_batch)} and "
      f"{fmt(m['geodetic'] / gb_geodetic)}; magsim.field's median / BM_FieldBatch/13 {fmt(m['py'] / gb_batch)}")
if args.field_only:
    raise SystemExit(0)


# --- run ---------------------------------------------------------------------------------------------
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


load_before = load()
python_run_s()  # warm-up
samples = {k: [] for k in ("cli_total", "cli_core", "py_total", "py_core")}
with tempfile.TemporaryDirectory() as tmp:
    for _ in range(args.repetitions):  # interleaved: CLI, Python, CLI, …
        total, core = cli_run_s(tmp)
        samples["cli_total"].append(total)
        samples["cli_core"].append(core)
        total, core = python_run_s()
        samples["py_total"].append(total)
        samples["py_core"].append(core)
m = {k: statistics.median(v) for k, v in samples.items()}
print(f"paper maneuver, logs off: medians of {args.repetitions} interleaved repetitions; load average before/after: "
      f"{load_before} / {load()}")
print(f"  CPU: CLI process {m['cli_total'] * 1e3:.2f} ms, magsim.run call {m['py_total'] * 1e3:.2f} ms, "
      f"ratio {fmt(m['py_total'] / m['cli_total'])}")
print(f"  run core (wall_time_s): CLI {m['cli_core'] * 1e3:.2f} ms, magsim.run {m['py_core'] * 1e3:.2f} ms, "
      f"ratio {fmt(m['py_core'] / m['cli_core'])}")
