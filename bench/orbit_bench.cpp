// Orbit speed.
//   BM_Sgp4Propagate            one SGP4 propagation of a near-Earth set (CBERS 2 of the verification
//                               set, perigee ~770 km), at a new time each call (target ≤ 1 µs)
//   BM_PaperManeuverOrbit/0|1|2 BM_PaperManeuver/0 (logging off) flown on the circular orbit of the
//                               paper config (0), on the same orbit as a keplerian+J2 one (1: e = 0,
//                               same a, i, Ω, ν = u0; RK4 at 0.5 s) and on a TLE (2: CBERS 2, SGP4 per
//                               step). The Keplerian cost is the ratio of the medians of /1 and /0
//                               (target ≤ 1.10); run with random interleaving.
#include <benchmark/benchmark.h>

#include "bench/closed_loop_timing.hpp"

#include "orbits/sgp4.hpp"
#include "orbits/tle.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/config/scenario_config.hpp"

namespace {

const std::string kConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";
const std::string kLine1 = "1 28057U 03049A   06177.78615833  .00000060  00000-0  35940-4 0  1836";
const std::string kLine2 = "2 28057  98.4283 247.6961 0000884  88.1964 271.9322 14.35478080140550";

void BM_Sgp4Propagate(benchmark::State& state) {
  const magsim::Sgp4 sgp4(magsim::ParseTle(kLine1, kLine2, "line 1", "line 2"), "bench");
  double t_min = 0.0;
  for (auto _ : state) {
    const magsim::Sgp4State s = sgp4.Propagate(t_min);
    benchmark::DoNotOptimize(s.r_TEME_km.data());
    t_min += 0.0083;  // 0.5 s
    if (t_min > 1440.0) t_min = 0.0;
  }
}
BENCHMARK(BM_Sgp4Propagate);

void BM_PaperManeuverOrbit(benchmark::State& state) {
  std::vector<std::string> sets = {"output.log_interval_s=0"};
  if (state.range(0) == 1) {
    sets.push_back("orbit={type: keplerian, altitude_km: 500, eccentricity: 0, sun_synchronous: true, j2: true}");
  } else if (state.range(0) == 2) {
    sets.push_back("orbit={type: tle, tle: ['" + kLine1 + "', '" + kLine2 + "']}");
    sets.push_back("epoch=2006-06-27T00:00:00Z");
  }
  TimeClosedLoop(state, magsim::LoadScenarioConfig(kConfig, sets));
}
BENCHMARK(BM_PaperManeuverOrbit)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
