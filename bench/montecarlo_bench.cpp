// Monte Carlo throughput: campaigns of the full paper maneuver (12 000 s at 0.5 s steps,
// three loops, degree-13 truth) through the same session/journal/thread code as `magsim mc`.
//   BM_McCampaign/100/1, /100/2   100 runs on 1 and 2 threads: runs/s (the 2-thread speed-up is the
//                                 ratio of the medians; the target is ≥ 1.8)
//   BM_McCampaign/1000/2          1000 runs on 2 threads, one iteration: wall time (target ≤ 20 s)
// The dispersions (inertia ±2 %, initial attitude ±0.5°) keep every run a full-length converging
// maneuver, so no early-stopping non-finite run flatters the rate.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sim/montecarlo/campaign.hpp"
#include "sim/montecarlo/campaign_spec.hpp"

namespace {

namespace fs = std::filesystem;

magsim::mc::CampaignSpec BenchSpec(const fs::path& dir, long long runs) {
  fs::create_directories(dir);
  const fs::path file = dir / "bench_mc.yaml";
  std::ofstream(file) << "base: " << MAGSIM_SOURCE_DIR << "/configs/paper_maneuver.yaml\n"
                      << "runs: " << runs << "\nseed: 1\n"
                      << "dispersions:\n"
                      << "  - {key: spacecraft.inertia_scale, normal: {mean: 1, std: 0.02}}\n"
                      << "  - {key: spacecraft.initial_attitude_deg, uniform: {min: -0.5, max: 0.5, size: 3}}\n";
  return magsim::mc::LoadCampaignSpec(file.string());
}

void BM_McCampaign(benchmark::State& state) {
  const long long runs = state.range(0);
  const auto dir = fs::temp_directory_path() / ("magsim_mc_bench_" + std::to_string(::getpid()));
  const magsim::mc::CampaignSpec spec = BenchSpec(dir, runs);
  for (auto _ : state) {
    magsim::mc::CampaignOptions o;
    o.output_dir = (dir / "out").string();
    o.threads = static_cast<int>(state.range(1));
    o.progress = false;
    fs::remove_all(o.output_dir);
    magsim::mc::RunCampaign(spec, o);
  }
  fs::remove_all(dir);
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(runs) * state.iterations(), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_McCampaign)->Args({100, 1})->Args({100, 2})->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_McCampaign)->Args({1000, 2})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
