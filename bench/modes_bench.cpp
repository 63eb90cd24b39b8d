// Flight-mode speed: configs/detumble_then_point.yaml, a 24 h detumble-then-point run at
// 0.5 s steps (172 800 steps), three loops, degree-13 truth, logs off (RunClosedLoop, no sink).
// Target: median ≤ 0.4 s. BM_DetumbleThenPointNoModes is the comparator in the same process: the same
// scenario flown as one PD mode (modes, bdot and unloading removed), so the ratio is the cost of the
// mode stage.
#include <benchmark/benchmark.h>

#include "sim/engine/closed_loop.hpp"
#include "sim/config/scenario_config.hpp"

namespace {

const std::string kConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/detumble_then_point.yaml";

void RunScenario(benchmark::State& state, bool with_modes) {
  magsim::ScenarioConfig config = magsim::LoadScenarioConfig(kConfig, {"output.log_interval_s=0"});
  if (!with_modes) config.flight = magsim::FlightModesConfig{};
  for (auto _ : state) {
    const magsim::RunSummary s = magsim::RunClosedLoop(config);
    benchmark::DoNotOptimize(s.loops.data());
  }
  state.counters["steps"] = static_cast<double>(config.StepCount());
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(config.StepCount()) * state.iterations(),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_DetumbleThenPoint(benchmark::State& state) { RunScenario(state, true); }
void BM_DetumbleThenPointNoModes(benchmark::State& state) { RunScenario(state, false); }

BENCHMARK(BM_DetumbleThenPoint)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DetumbleThenPointNoModes)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
