// Closed-loop speed: the paper maneuver, 12 000 s at 0.5 s steps, three loops with the
// degree-13 truth, in-process.
//   BM_PaperManeuver/0   logging off (RunClosedLoop, no sink)
//   BM_PaperManeuver/1   1 Hz CSV logs of all three loops and the summaries written to a new
//                        directory (RunAndWrite, the same code path as `magsim run`); the previous
//                        iteration's directory is deleted with the clock stopped
//   BM_PaperManeuver/2   the same, but into the directory of the previous iteration: replacing
//                        old logs makes the kernel free their pages inside the timed rename
// The logging overhead is the ratio of the medians of /1 and /0.
//   BM_DeterminationMekf24h  configs/determination_mekf.yaml for 24 h at 1 Hz, logging off (below)
#include <benchmark/benchmark.h>

#include "bench/closed_loop_timing.hpp"
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/engine/closed_loop.hpp"
#include "sim/io/general_format.hpp"
#include "sim/outputs/run_writer.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/config/scenario_config.hpp"

namespace {

const std::string kConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

void BM_PaperManeuver(benchmark::State& state) {
  const int variant = static_cast<int>(state.range(0));
  const magsim::ScenarioConfig config =
      magsim::LoadScenarioConfig(kConfig, {variant == 0 ? "output.log_interval_s=0" : "output.log_interval_s=1"});
  const auto dir = std::filesystem::temp_directory_path() / ("magsim_bench_" + std::to_string(::getpid()));
  for (auto _ : state) {
    if (variant == 1) {
      state.PauseTiming();
      std::filesystem::remove_all(dir);
      state.ResumeTiming();
    }
    const magsim::RunSummary s = variant == 0 ? magsim::RunClosedLoop(config) : magsim::RunAndWrite(config, dir.string());
    benchmark::DoNotOptimize(s.loops.data());
  }
  std::filesystem::remove_all(dir);
  state.counters["steps"] = static_cast<double>(config.StepCount());
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(config.StepCount()) * state.iterations(),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_PaperManeuver)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The cost of the environment torques on the paper maneuver, logging off:
//   BM_PaperManeuverDisturbed/0  as BM_PaperManeuver/0 (no disturbance)
//   BM_PaperManeuverDisturbed/1  every source on: gravity gradient, a residual dipole, drag on a
//                                1.0 × 1.2 × 0.8 m box with Harris–Priester density (the Sun and the
//                                bulge every step) and solar radiation pressure on the same box
//   BM_PaperManeuverDisturbed/2  gravity gradient and the residual dipole only
//   BM_PaperManeuverDisturbed/3  drag only (Harris–Priester: with the Sun)
//   BM_PaperManeuverDisturbed/4  solar radiation pressure only (with the Sun and the shadow)
//   BM_PaperManeuverDisturbed/5  as /1 with the exponential density (Table 8-4: no bulge, no pow)
// The overhead is the ratio of the medians of /1 and /0 (run them interleaved:
// --benchmark_enable_random_interleaving=true --benchmark_repetitions=N).
void BM_PaperManeuverDisturbed(benchmark::State& state) {
  const int variant = static_cast<int>(state.range(0));
  const bool all = variant == 1 || variant == 5;
  std::vector<std::string> sets{"output.log_interval_s=0",
                                "spacecraft.box={dimensions_m: [1.0, 1.2, 0.8], com_offset_B_m: [0, 0, 0.05], "
                                "specular: 0.1, diffuse: 0.2}",
                                variant == 5 ? "environment.atmosphere=exponential" : "environment.atmosphere=harris_priester"};
  if (all || variant == 2) {
    sets.insert(sets.end(), {"disturbances.gravity_gradient=true", "disturbances.residual_dipole_Am2=[0.05, 0, 0.02]"});
  }
  if (all || variant == 3) sets.emplace_back("disturbances.aerodynamic=true");
  if (all || variant == 4) sets.emplace_back("disturbances.solar_radiation=true");
  TimeClosedLoop(state, magsim::LoadScenarioConfig(kConfig, sets));
}
BENCHMARK(BM_PaperManeuverDisturbed)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();

// The parts of the logging overhead, each alone on one thread:
//   BM_PaperManeuverSamplesOnly  the simulation producing its 1 Hz samples into a sink that drops them
//   BM_LoopCsvWriter/<digits>    formatting and writing one loop's 12 000 recorded samples
void BM_PaperManeuverSamplesOnly(benchmark::State& state) {
  const magsim::ScenarioConfig config = magsim::LoadScenarioConfig(kConfig, {"output.log_interval_s=1"});
  for (auto _ : state) {
    const magsim::RunSummary s = magsim::RunClosedLoop(
        config, [](std::size_t, magsim::LogRow x) { benchmark::DoNotOptimize(x.data()); });
    benchmark::DoNotOptimize(s.loops.data());
  }
}
BENCHMARK(BM_PaperManeuverSamplesOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

// The dipole loop's 12 000 rows of the paper maneuver at 1 Hz, as the logs receive them.
struct DipoleLog {
  magsim::LogLayout layout;
  std::vector<std::vector<double>> rows;
};
DipoleLog DipoleLoopRows() {
  const magsim::ScenarioConfig config = magsim::LoadScenarioConfig(kConfig, {"output.log_interval_s=1"});
  DipoleLog log{magsim::LoopLogLayout(config), {}};
  magsim::RunClosedLoop(config, [&](std::size_t loop, magsim::LogRow x) {
    if (config.loops[loop].name == "dipole") log.rows.emplace_back(x.begin(), x.end());
  });
  return log;
}

void BM_LoopCsvWriter(benchmark::State& state) {
  const DipoleLog log = DipoleLoopRows();
  const auto path = std::filesystem::temp_directory_path() / ("magsim_bench_" + std::to_string(::getpid()) + ".csv");
  for (auto _ : state) {
    state.PauseTiming();  // a new file each time: replacing the old one would be timed too
    std::filesystem::remove(path);
    state.ResumeTiming();
    magsim::LoopCsvWriter writer(path.string(), log.layout, static_cast<int>(state.range(0)));
    for (const auto& x : log.rows) writer.Write(magsim::LogRow(x.data(), x.size()));
    writer.Commit();
  }
  std::filesystem::remove(path);
  state.counters["ns_per_number"] =
      benchmark::Counter(static_cast<double>(log.layout.numeric().size() * log.rows.size()) * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LoopCsvWriter)->Arg(9)->Arg(17)->Unit(benchmark::kMillisecond)->UseRealTime();

// Every number of the dipole loop's log (each row scaled to its columns' units) formatted into memory:
// std::to_chars shortest round trip (/0, what the logs used before), FormatGeneral with 9 digits
// (/1, the default) and snprintf("%.9g") (/2, the same text through the C library).
void BM_FormatLogValues(benchmark::State& state) {
  std::vector<double> values;
  const DipoleLog log = DipoleLoopRows();
  for (const auto& row : log.rows) {
    for (std::size_t i = 0; i < log.layout.numeric().size(); ++i) values.push_back(row[i] * log.layout.numeric()[i].scale);
  }
  std::vector<char> text(values.size() * (magsim::kMaxGeneralChars + 1));
  for (auto _ : state) {
    char* p = text.data();
    for (double v : values) {
      switch (state.range(0)) {
        case 0: p = std::to_chars(p, p + magsim::kMaxGeneralChars, v).ptr; break;
        case 1: p = magsim::FormatGeneral(p, v, 9); break;
        default: p += std::snprintf(p, magsim::kMaxGeneralChars + 1, "%.9g", v); break;
      }
      *p++ = ',';
    }
    benchmark::DoNotOptimize(p);
  }
  state.counters["ns_per_number"] = benchmark::Counter(static_cast<double>(values.size()) * state.iterations(),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FormatLogValues)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// A 24 h on-board determination run: configs/determination_mekf.yaml (three loops — ideal, dipole,
// igrf — each with a gyro, a noisy magnetometer, a coarse sun sensor and the MEKF, the Sun and the
// conical shadow computed every step) at step = control period = 1 s for 86 400 s, logging off.
// Target: ≤ 1 s per run for the three loops (the median of the repetitions).
void BM_DeterminationMekf24h(benchmark::State& state) {
  const magsim::ScenarioConfig c = magsim::LoadScenarioConfig(
      std::string(MAGSIM_SOURCE_DIR) + "/configs/determination_mekf.yaml", {"duration_s=86400", "output.log_interval_s=0"});
  for (auto _ : state) {
    const magsim::RunSummary s = magsim::RunClosedLoop(c);
    benchmark::DoNotOptimize(s.loops.data());
  }
}
BENCHMARK(BM_DeterminationMekf24h)->Unit(benchmark::kMillisecond);

}  // namespace
