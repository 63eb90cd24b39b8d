// Flight-mode speed: configs/detumble_then_point.yaml, a 24 h detumble-then-point run at
// 0.5 s steps (172 800 steps), three loops, degree-13 truth, logs off (RunClosedLoop, no sink):
// B-dot, then the quaternion law with the flight software's rod limit. Target: median ≤ 0.4 s.
// Comparators in the same process: BM_DetumbleThenPointNoModes, the same scenario flown as one PD
// mode (modes, bdot and unloading removed), so the ratio is the cost of the mode stage; and
// BM_DetumbleThenPointPaperPd, the same sequence with the paper's PD as pointing law, so the ratio
// is the cost of the quaternion law against the PD.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "sim/engine/closed_loop.hpp"
#include "sim/config/scenario_config.hpp"

namespace {

const std::string kConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/detumble_then_point.yaml";

void RunScenario(benchmark::State& state, bool with_modes, bool paper_pd = false) {
  std::vector<std::string> sets = {"output.log_interval_s=0"};
  if (paper_pd) sets.insert(sets.end(), {"modes[1].law=pd", "quaternion_pd=null"});
  magsim::ScenarioConfig config = magsim::LoadScenarioConfig(kConfig, sets);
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
void BM_DetumbleThenPointPaperPd(benchmark::State& state) { RunScenario(state, true, true); }

BENCHMARK(BM_DetumbleThenPoint)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DetumbleThenPointNoModes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DetumbleThenPointPaperPd)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
