// Set-up of a Monte Carlo campaign over a TLE catalogue (`tle_catalog` with grid: true): reading the
// campaign, the catalogue, checking every entry and planning the runs, up to the first run.
//   BM_TleCatalogSetup/N   LoadCampaignSpec + CampaignSession (output directory, journal, the list of
//                          pending runs) for a synthetic catalogue of N entries (tests/synthetic_tle.hpp),
//                          one run per entry. Target: N = 100 000 (the documented cap) in ≤ 2 s; the
//                          set-up must grow linearly (the ratio of the medians /100000 : /10000 ≈ 10).
//   BM_TleCatalogParse/N   the comparator in the same process: ReadTleFile of the same file alone, the
//                          least any set-up must do. The ratio Setup/Parse is the cost of the rest.
// Each iteration touches the catalogue first, so that the per-process parse cache
// (orbits/tle.hpp ReadTleCatalog) is missed as it is by a fresh `magsim mc`.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "orbits/tle.hpp"
#include "sim/montecarlo/campaign.hpp"
#include "sim/montecarlo/campaign_spec.hpp"
#include "tests/synthetic_tle.hpp"

namespace {

namespace fs = std::filesystem;

struct CatalogCampaign {
  fs::path dir, catalog, spec;
};

CatalogCampaign WriteCampaign(int entries) {
  CatalogCampaign c;
  c.dir = fs::temp_directory_path() / ("magsim_tle_bench_" + std::to_string(::getpid()) + "_" + std::to_string(entries));
  fs::create_directories(c.dir);
  c.catalog = c.dir / "catalog.tle";
  c.spec = c.dir / "mc.yaml";
  std::ofstream(c.catalog) << magsim_test::SyntheticTleCatalog(entries);
  std::ofstream(c.spec) << "base: " << MAGSIM_SOURCE_DIR << "/configs/paper_maneuver.yaml\n"
                        << "runs: " << entries << "\nseed: 1\n"
                        << "set:\n  - epoch=2006-06-27T00:00:00Z\n  - duration_s=600\n"
                        << "  - \"orbit={type: tle, tle_file: '" << c.catalog.string() << "', tle_name: SAT 000000}\"\n"
                        << "dispersions:\n  - {name: satellite, tle_catalog: {file: catalog.tle, grid: true}}\n";
  return c;
}

// A new modification time: the parse cache sees a changed file.
void Touch(const fs::path& file) {
  fs::last_write_time(file, fs::file_time_type::clock::now());
}

void BM_TleCatalogSetup(benchmark::State& state) {
  const CatalogCampaign c = WriteCampaign(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    state.PauseTiming();
    Touch(c.catalog);
    fs::remove_all(c.dir / "out");
    state.ResumeTiming();
    const magsim::mc::CampaignSpec spec = magsim::mc::LoadCampaignSpec(c.spec.string());
    magsim::mc::CampaignOptions o;
    o.output_dir = (c.dir / "out").string();
    o.progress = false;
    const magsim::mc::CampaignSession session(spec, o);
    benchmark::DoNotOptimize(session.pending().size());
  }
  fs::remove_all(c.dir);
  state.counters["entries_per_s"] =
      benchmark::Counter(static_cast<double>(state.range(0)) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TleCatalogSetup)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TleCatalogParse(benchmark::State& state) {
  const CatalogCampaign c = WriteCampaign(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(magsim::ReadTleFile(c.catalog.string()).size());
  fs::remove_all(c.dir);
}
BENCHMARK(BM_TleCatalogParse)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
