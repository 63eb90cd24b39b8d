// Study `detumble_gain`: detumble time against the B-dot gain, k/k* from 0.1 to 10, for
// seeded random initial rates at several inclinations, for each B-dot variant, with the scenario's
// rod limit (saturating) and, optionally, without any limit.
//   normalized  k = ratio · k*, k* = 2 n (1 + sin ξ_m) J_min (Avanzini & Giulietti 2012), resolved
//               per inclination by the run itself;
//   classic     k = ratio · k*/B̄², B̄² the mean |B|² along the first orbit: for a field that only
//               rotates, classic and normalized then command the same dipole on average;
//   bang_bang   no gain: one point per case at the rod limit (ratio column empty).
// Each case is the scenario (first mode bdot with a rate exit) with one loop, the truth's model.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Mean |B_true|² along the first orbit [T²], from a run of the scenario's pointing-free first orbit.
double MeanFieldSquared_T2(ScenarioConfig c) {
  const double period_s =
      2.0 * kPi / std::sqrt(kEarthMu_m3_s2 / std::pow(kOrbitReferenceRadius_m + c.orbit.circular.altitude_m, 3));
  c.duration_s = std::round(period_s / c.step_s) * c.step_s;
  c.log_interval_s = c.step_s;
  const LoopColumns col = LoopLogColumns(c);
  double sum = 0.0;
  long long n = 0;
  RunClosedLoop(c, [&](std::size_t, LogRow s) {
    sum += Eigen::Vector3d(s[col.B_true], s[col.B_true + 1], s[col.B_true + 2]).squaredNorm();
    ++n;
  });
  return sum / static_cast<double>(n);
}

}  // namespace

void RunDetumbleGain(StudyRun& run) {
  YamlReader& r = run.config;
  const std::string scenario_path = r.String("scenario", "configs/cubesat_detumble.yaml");
  const double duration_s = ReadBounded(r, "duration_s", 28800.0, 1.0, 1e7);
  const std::vector<double> log_ratios = ReadRange(r, "log10_gain_ratio", -1.0, 1.0, 0.25, -3.0, 3.0, 100);
  const std::vector<double> inclinations = ReadRange(r, "inclination_deg", 30.0, 90.0, 30.0, 0.0, 180.0, 50);
  const int cases = ReadBoundedInteger(r, "cases", 8, 1, 10000);
  const double rate_deg_s = ReadBounded(r, "max_rate_deg_s", 10.0, 0.0, 360.0);
  const int seed = ReadBoundedInteger(r, "seed", 1, 0, 2000000000);
  const bool also_unlimited = r.Bool("also_unlimited", true);
  r.RejectUnknownKeys();

  ScenarioConfig base = LoadScenarioConfig(scenario_path, {"duration_s=" + std::to_string(duration_s)});
  if (base.flight.modes.empty() || base.flight.modes[0].law->role != LawRole::kDetumble || !base.flight.modes[0].exit ||
      base.orbit.type != OrbitType::kCircular) {
    r.Fail("scenario", "the scenario must fly a circular orbit and its first mode must be law: bdot with an exit on the rate");
  }
  base.log_interval_s = 0.0;
  base.loops = {LoopConfig{"truth", Actuation::kAllocation, LoopField::kModel, base.field.truth}};
  base.orbit.sun_synchronous = false;
  base.orbit.inclination_given = true;

  CsvTable& table = run.output.Table(
      "detumble_gain.csv", {"variant", "rod_limit_Am2", "inclination_deg", "gain_ratio", "case", "gain",
                            "detumble_time_s", "rod_saturated_fraction"});
  std::vector<double> rod_limits = {base.actuators.max_rod_dipole_Am2[0]};  // one limit for every rod
  if (also_unlimited && std::isfinite(rod_limits[0])) rod_limits.push_back(kUnlimited);
  run.results.String("scenario", scenario_path);
  run.results.Number("duration_s", duration_s);
  run.results.Integer("cases", cases);
  run.results.BeginArray("groups");  // one per (variant, rod limit, inclination, ratio)

  for (double inclination_deg : inclinations) {
    ScenarioConfig inc = base;
    inc.orbit.inclination_rad = inclination_deg * kDegToRad;
    inc.orbit.circular.inclination_rad = inc.orbit.inclination_rad;
    inc.flight.bdot = BdotConfig{BdotVariant::kNormalized, 0.0, true};
    const double k_star = CheckScenario(inc).bdot_gain_resolved;
    const double B2 = MeanFieldSquared_T2(inc);
    // The same seeded initial rates for every variant, gain and limit at this inclination.
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 1000003ULL + static_cast<std::uint64_t>(inclination_deg * 1000));
    std::uniform_real_distribution<double> rate(-rate_deg_s * kDegToRad, rate_deg_s * kDegToRad);
    std::vector<std::array<double, 3>> rates(static_cast<std::size_t>(cases));
    for (auto& w : rates) w = {rate(rng), rate(rng), rate(rng)};

    for (double limit : rod_limits) {
      for (const char* variant : {"classic", "normalized", "bang_bang"}) {
        const bool bang = std::string(variant) == "bang_bang";
        if (bang && !std::isfinite(limit)) continue;  // bang-bang needs a limit
        const std::vector<double> ratios = bang ? std::vector<double>{std::nan("")} : log_ratios;
        for (double log_ratio : ratios) {
          const double ratio = bang ? std::nan("") : std::pow(10.0, log_ratio);
          ScenarioConfig c = inc;
          c.actuators.max_rod_dipole_Am2 = {limit, limit, limit};
          BdotConfig& bdot = *c.flight.bdot;
          bdot.gain_avanzini_giulietti = false;
          bdot.variant = *ValueNamed(variant, std::span<const EnumName<BdotVariant>>(kBdotVariantNames));
          bdot.gain = bang ? 0.0 : bdot.variant == BdotVariant::kClassic ? ratio * k_star / B2 : ratio * k_star;
          std::vector<double> times;
          int never = 0;
          for (int i = 0; i < cases; ++i) {
            c.spacecraft.initial_rate_rad_s = rates[static_cast<std::size_t>(i)];
            const RunSummary s = RunClosedLoop(c);
            const LoopMetrics& m = s.loops[0];
            // A loop that diverges later (unlimited rods in the pointing mode) has still detumbled.
            const double t = m.detumble_time_s;
            if (std::isfinite(t)) {
              times.push_back(t);
            } else {
              ++never;
            }
            // Empty cells, never nan/inf text: no limit, no gain ratio (bang-bang), never detumbled.
            table.AddRow({variant, std::isfinite(limit) ? CsvCell(limit) : CsvCell("unlimited"),
                          inclination_deg, bang ? CsvCell("") : CsvCell(ratio), i,
                          bang ? CsvCell("") : CsvCell(c.flight.bdot->gain), std::isfinite(t) ? CsvCell(t) : CsvCell(""),
                          static_cast<double>(m.rod_saturated_steps) / static_cast<double>(s.steps)});
          }
          run.results.BeginObject();
          run.results.String("variant", variant);
          run.results.Number("rod_limit_Am2", limit);
          run.results.Number("inclination_deg", inclination_deg);
          run.results.Number("gain_ratio", ratio);
          run.results.Number("k_star_Nms", k_star);
          run.results.Number("median_detumble_time_s", Median(times));
          run.results.Number("never_detumbled_fraction", static_cast<double>(never) / cases);
          run.results.EndObject();
        }
      }
    }
  }
  run.results.EndArray();
}

}  // namespace magsim
