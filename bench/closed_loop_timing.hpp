#pragma once
// The timed body shared by the closed-loop benchmarks that vary the configuration: RunClosedLoop of
// `config` (no logs) per iteration, and the cost per integration step as a counter.
#include <benchmark/benchmark.h>

#include "sim/config/scenario_config.hpp"
#include "sim/engine/closed_loop.hpp"

inline void TimeClosedLoop(benchmark::State& state, const magsim::ScenarioConfig& config) {
  for (auto _ : state) {
    const magsim::RunSummary s = magsim::RunClosedLoop(config);
    benchmark::DoNotOptimize(s.loops.data());
  }
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(config.StepCount()) * state.iterations(),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
