// magsim_bench: all Google Benchmark programs of the project in one binary (filter with
// --benchmark_filter). Run through scripts/bench_table.py for medians and ratios.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
