// Closed-loop speed (issue 3): the paper maneuver, 12 000 s at 0.5 s steps, three loops with the
// degree-13 truth, in-process.
//   BM_PaperManeuver/0   logging off (RunClosedLoop, no sink)
//   BM_PaperManeuver/1   1 Hz CSV logs of all three loops written to a temporary directory
//                        (RunAndWrite, the same code path as `magsim run`)
// The logging overhead is the ratio of the two medians.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "sim/closed_loop.hpp"
#include "sim/run_command.hpp"
#include "sim/scenario_config.hpp"

namespace {

const std::string kConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

void BM_PaperManeuver(benchmark::State& state) {
  const bool logging = state.range(0) != 0;
  const magsim::ScenarioConfig config =
      magsim::LoadScenarioConfig(kConfig, {logging ? "output.log_interval_s=1" : "output.log_interval_s=0"});
  const auto dir = std::filesystem::temp_directory_path() / ("magsim_bench_" + std::to_string(::getpid()));
  for (auto _ : state) {
    const magsim::RunSummary s = logging ? magsim::RunAndWrite(config, dir.string()) : magsim::RunClosedLoop(config);
    benchmark::DoNotOptimize(s.loops.data());
  }
  std::filesystem::remove_all(dir);
  state.counters["steps"] = static_cast<double>(config.StepCount());
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(config.StepCount()) * state.iterations(),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_PaperManeuver)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

