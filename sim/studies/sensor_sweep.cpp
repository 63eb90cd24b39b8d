// Study `sensor_sweep`: model or magnetometer? The paper maneuver (a `magsim run`
// scenario, configs/paper_maneuver.yaml) flown by three allocation loops side by side: the
// scenario's `dipole` and `igrf` loops (on-board models rotated into body axes with the ESTIMATED
// attitude) and `mag` (allocation with the magnetometer reading). One sensor error is swept at a
// time, the others ideal:
//   noise_nT            magnetometer white noise, 1σ per axis            (only the mag loop reads it)
//   misalignment_deg    magnetometer 3-2-1 misalignment, the swept angle times
//                       misalignment_pattern per axis                   (only the mag loop)
//   attitude_noise_deg  attitude-knowledge noise per Euler angle, 1σ    (all three loops: the
//                       controller and the model rotation use the estimate)
// for every orbit and seed (the scenario's `seed:`). Each run is independent and its results are
// stored by its index, so the tables are byte-identical whatever the thread count. Per run: each
// loop's effort integrals, convergence and ∫|τ_applied − T_c| dt (what the allocation failed to
// deliver), and the penalty of dipole and mag against igrf (sim/run_outputs.hpp ComputeLoopPenalties).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/io/general_format.hpp"
#include "sim/montecarlo/statistics.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/studies/parallel_runs.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {
namespace {

constexpr std::array<const char*, 3> kLoops = {"dipole", "igrf", "mag"};  // CSV and summary order
constexpr std::array<const char*, 3> kSwept = {"noise_nT", "misalignment_deg", "attitude_noise_deg"};
constexpr std::size_t kMaxRuns = 1000000;

struct SweepOrbit {
  std::string name;
  bool from_scenario{true};   ///< no inclination_deg given: the scenario's own orbit
  double inclination_deg{0};  ///< flown inclination (resolved for a sun-synchronous scenario orbit)
  ScenarioConfig config;      ///< the scenario at this orbit, loops dipole / igrf / mag, no logs
};

struct SweepRun {
  std::size_t orbit;
  std::size_t swept;  ///< index into kSwept
  double value;       ///< in the swept key's unit
  std::uint64_t seed;
};

struct LoopOutcome {
  std::string status;
  bool converged{false};
  double effort_roll_Nms{0}, effort_yaw_Nms{0};
  double dipole_effort_Am2s{0};
  double torque_error_Nms{0};  ///< ∫|τ_applied − T_c| dt (vector norm); not finite once a sample was not
  double max_final_error_deg{0};
  double settling_time_s{0};   ///< NaN: never settled
};

struct RunOutcome {
  std::array<LoopOutcome, 3> loops;
  std::array<Penalties, 2> penalties;  ///< dipole, mag against igrf
};

std::vector<SweepOrbit> ReadOrbits(YamlReader& r) {
  std::vector<SweepOrbit> orbits;
  std::vector<YamlReader> list = r.List("orbits");
  if (!r.Has("orbits")) {
    orbits.push_back({"paper", true, 0.0, {}});
    orbits.push_back({"i45", false, 45.0, {}});
    return orbits;
  }
  r.Require(!list.empty() && list.size() <= 20, "orbits", "needs 1 to 20 orbits {name, inclination_deg}");
  for (YamlReader& e : list) {
    SweepOrbit o;
    o.name = e.RequiredWord("name", "a CSV cell");
    for (const SweepOrbit& other : orbits) e.Require(other.name != o.name, "name", "must be unique");
    o.from_scenario = !e.Has("inclination_deg");
    if (!o.from_scenario) o.inclination_deg = ReadBounded(e, "inclination_deg", 0.0, 0.0, 180.0);
    e.RejectUnknownKeys();
    orbits.push_back(o);
  }
  return orbits;
}

// The scenario's loop `name`: an allocation loop with an on-board model, or a located error.
LoopConfig ModelLoop(YamlReader& r, const ScenarioConfig& c, const std::string& name) {
  for (const LoopConfig& l : c.loops) {
    if (l.name == name && !l.ideal() && !l.field_from_magnetometer()) return l;
  }
  r.Fail("scenario", "must have an allocation loop named " + name + " with an on-board model (the paper's loops)");
}

LoopOutcome Outcome(const LoopMetrics& m, double torque_error_Nms) {
  LoopOutcome o;
  o.status = m.status;
  o.converged = m.converged;
  o.effort_roll_Nms = m.effort_applied_Nms.x();
  o.effort_yaw_Nms = m.effort_applied_Nms.z();
  o.dipole_effort_Am2s = m.dipole_effort_Am2s;
  o.torque_error_Nms = torque_error_Nms;
  for (double e : m.final_error_rad) o.max_final_error_deg = std::max(o.max_final_error_deg, std::fabs(e) * kRadToDeg);
  o.settling_time_s = m.settling_time_s;
  return o;
}

RunOutcome FlyRun(const SweepOrbit& orbit, const SweepRun& run, const std::array<double, 3>& pattern) {
  ScenarioConfig c = orbit.config;
  c.seed = run.seed;
  if (run.swept == 0) c.sensors.magnetometer.noise_T = run.value * 1e-9;
  if (run.swept == 1) {
    for (std::size_t i = 0; i < 3; ++i) c.sensors.magnetometer.misalignment_rad[i] = pattern[i] * run.value * kDegToRad;
  }
  if (run.swept == 2) c.sensors.attitude.noise_rad = run.value * kDegToRad;
  // Every step reaches the sink (log_interval_s = step_s): the torque error sum is exact. The last
  // sample (t = duration) is not held over a step, as in the loop's own effort integrals.
  c.log_interval_s = c.step_s;
  const double last_step_s = c.duration_s - 0.5 * c.step_s;
  std::array<double, 3> torque_error{0, 0, 0};
  const LoopColumns col = LoopLogColumns(c);
  const RunSummary s = RunClosedLoop(c, [&](std::size_t i, LogRow x) {
    const Eigen::Vector3d T_applied_B_Nm(x[col.T_applied], x[col.T_applied + 1], x[col.T_applied + 2]);
    const Eigen::Vector3d T_commanded_B_Nm(x[col.T_c], x[col.T_c + 1], x[col.T_c + 2]);
    if (x[col.time] < last_step_s) torque_error[i] += (T_applied_B_Nm - T_commanded_B_Nm).norm() * c.step_s;
  });
  RunOutcome out;
  for (std::size_t i = 0; i < 3; ++i) out.loops[i] = Outcome(s.loops[i], torque_error[i]);
  const auto penalties = ComputeLoopPenalties(s, "igrf");  // dipole, then mag (the loops' order)
  out.penalties = {penalties.at(0).second, penalties.at(1).second};
  return out;
}

// Runs every case on `threads` threads (0: all cores), each result stored at its own index.
std::vector<RunOutcome> FlyAll(const std::vector<SweepOrbit>& orbits, const std::vector<SweepRun>& runs,
                               const std::array<double, 3>& pattern, int threads) {
  std::vector<RunOutcome> outcomes(runs.size());
  RunIndexedInParallel(runs.size(), threads, "sensor_sweep", "runs",
                       [&](std::size_t i) { outcomes[i] = FlyRun(orbits[runs[i].orbit], runs[i], pattern); });
  return outcomes;
}

CsvCell Optional(double v) { return std::isfinite(v) ? CsvCell(v) : CsvCell(""); }

// What the crossings compare, per group (NaN: no run gave the value).
struct GroupMedians {
  std::array<long long, 3> converged{0, 0, 0};  ///< runs per loop
  std::array<double, 2> abs_penalty_percent{std::nan(""), std::nan("")};  ///< |roll+yaw penalty| of dipole, mag
  std::array<double, 3> torque_error_Nms{std::nan(""), std::nan(""), std::nan("")};
};

// One group = (orbit, swept key, value) over the seeds: convergence per loop, the penalty
// distributions of dipole and mag against igrf, and each loop's median torque error.
GroupMedians WriteGroup(JsonWriter& j, const std::vector<const RunOutcome*>& group) {
  GroupMedians g;
  j.BeginObject("converged_fraction");
  for (std::size_t l = 0; l < kLoops.size(); ++l) {
    g.converged[l] = std::count_if(group.begin(), group.end(), [&](const RunOutcome* o) { return o->loops[l].converged; });
    j.Number(kLoops[l], static_cast<double>(g.converged[l]) / static_cast<double>(group.size()));
  }
  j.EndObject();
  for (std::size_t p = 0; p < 2; ++p) {
    std::vector<double> signed_pct, abs_pct, dipole_pct;
    for (const RunOutcome* o : group) {
      const Penalties& q = o->penalties[p];
      if (!q.available || !std::isfinite(q.roll_yaw)) continue;
      signed_pct.push_back(q.roll_yaw);
      abs_pct.push_back(std::fabs(q.roll_yaw));
      dipole_pct.push_back(q.dipole_effort);
    }
    j.BeginObject(p == 0 ? "dipole_vs_igrf" : "mag_vs_igrf");
    const mc::Distribution abs_distribution = mc::Describe(abs_pct);
    g.abs_penalty_percent[p] = abs_distribution.median;  // NaN when no run gave a penalty
    mc::WriteDistribution(j, "roll_yaw_penalty_percent", mc::Describe(signed_pct));
    mc::WriteDistribution(j, "abs_roll_yaw_penalty_percent", abs_distribution);
    mc::WriteDistribution(j, "dipole_effort_penalty_percent", mc::Describe(dipole_pct));
    j.EndObject();
  }
  j.BeginObject("torque_error_Nms_median");
  for (std::size_t l = 0; l < kLoops.size(); ++l) {
    std::vector<double> v;
    for (const RunOutcome* o : group) {
      if (std::isfinite(o->loops[l].torque_error_Nms)) v.push_back(o->loops[l].torque_error_Nms);
    }
    g.torque_error_Nms[l] = mc::Describe(v).median;  // NaN when empty
    j.Number(kLoops[l], g.torque_error_Nms[l]);
  }
  j.EndObject();
  return g;
}

}  // namespace

void RunSensorSweep(StudyRun& run) {
  YamlReader& r = run.config;
  const std::string scenario_path = r.String("scenario", "configs/paper_maneuver.yaml");
  const double duration_s = ReadBounded(r, "duration_s", 0.0, 0.0, 1e7);  // 0: the scenario's own
  std::vector<SweepOrbit> orbits = ReadOrbits(r);
  std::array<std::vector<double>, 3> values = {
      ReadNumberList(r, "noise_nT", {0, 10, 30, 100, 300, 1000}, 0.0, 1e5, 100),  // the loader's ranges
      ReadNumberList(r, "misalignment_deg", {0, 0.5, 1, 2, 5}, 0.0, 10.0, 100),
      ReadNumberList(r, "attitude_noise_deg", {0, 0.05, 0.1, 0.5, 1}, 0.0, 10.0, 100)};
  const std::array<double, 3> pattern = r.Vector3("misalignment_pattern", {1, 1, 1});
  for (double f : pattern) r.Require(std::fabs(f) <= 1.0, "misalignment_pattern", "entries must be within [−1, 1]");
  const int seeds = ReadBoundedInteger(r, "seeds", 8, 1, 1000);
  const int first_seed = ReadBoundedInteger(r, "first_seed", 1, 0, 2000000000);
  r.RejectUnknownKeys();
  r.Require(!values[0].empty() || !values[1].empty() || !values[2].empty(), "noise_nT",
            "noise_nT, misalignment_deg and attitude_noise_deg are all empty: nothing to sweep");
  const std::size_t values_total = values[0].size() + values[1].size() + values[2].size();
  const std::size_t total = orbits.size() * values_total * static_cast<std::size_t>(seeds);  // ≤ 20·300·1000
  r.Require(total <= kMaxRuns, "seeds", "orbits × values × seeds exceeds " + std::to_string(kMaxRuns) + " runs");

  std::vector<std::string> sets = {"output.log_interval_s=0"};
  if (duration_s > 0.0) sets.push_back("duration_s=" + FormatDouble(duration_s));
  for (SweepOrbit& o : orbits) {
    std::vector<std::string> orbit_sets = sets;
    if (!o.from_scenario) {
      orbit_sets.push_back("orbit.sun_synchronous=false");
      orbit_sets.push_back("orbit.inclination_deg=" + FormatDouble(o.inclination_deg));
    }
    ScenarioConfig c = LoadScenarioConfig(scenario_path, orbit_sets);
    if (o.from_scenario) o.inclination_deg = c.orbit.circular.inclination_rad * kRadToDeg;
    // The scenario's sensors are replaced by ideal ones: each run sets the one error it sweeps.
    c.sensors = SensorsConfig{};
    c.loops = {ModelLoop(r, c, "dipole"), ModelLoop(r, c, "igrf"), LoopConfig{"mag", Actuation::kAllocation, LoopField::kMagnetometer, FieldSpec{}}};
    c.penalty_reference = "igrf";
    CheckScenario(c);  // model files and validity, before any run starts
    o.config = c;
  }

  std::vector<SweepRun> runs;
  runs.reserve(total);
  for (std::size_t o = 0; o < orbits.size(); ++o) {
    for (std::size_t k = 0; k < kSwept.size(); ++k) {
      for (double v : values[k]) {
        for (int s = 0; s < seeds; ++s) runs.push_back({o, k, v, static_cast<std::uint64_t>(first_seed) + static_cast<std::uint64_t>(s)});
      }
    }
  }
  const std::vector<RunOutcome> outcomes = FlyAll(orbits, runs, pattern, run.threads);

  std::vector<std::string> columns = {"orbit", "inclination_deg", "swept", "noise_nT", "misalignment_deg",
                                      "attitude_noise_deg", "seed"};
  for (const char* l : kLoops) {
    for (const char* c : {"_status", "_converged", "_max_final_error_deg", "_settling_time_s", "_effort_roll_Nms",
                          "_effort_yaw_Nms", "_dipole_effort_Am2s", "_torque_error_Nms"}) {
      columns.push_back(std::string(l) + c);
    }
  }
  for (const char* l : {"dipole", "mag"}) {
    for (const char* c : {"_penalty_roll_percent", "_penalty_yaw_percent", "_penalty_roll_yaw_percent", "_penalty_dipole_effort_percent"}) {
      columns.push_back(std::string(l) + c);
    }
  }
  CsvTable& table = run.output.Table("sensor_sweep.csv", columns);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& x = runs[i];
    const RunOutcome& o = outcomes[i];
    std::vector<CsvCell> row = {orbits[x.orbit].name, orbits[x.orbit].inclination_deg, kSwept[x.swept],
                                x.swept == 0 ? x.value : 0.0, x.swept == 1 ? x.value : 0.0,
                                x.swept == 2 ? x.value : 0.0, std::to_string(x.seed)};
    for (const LoopOutcome& l : o.loops) {
      row.insert(row.end(), {l.status, l.converged ? "true" : "false", l.max_final_error_deg, Optional(l.settling_time_s),
                             l.effort_roll_Nms, l.effort_yaw_Nms, l.dipole_effort_Am2s, Optional(l.torque_error_Nms)});
    }
    // Empty cells: a loop that did not finish (no penalty, no finite torque error) or never settled.
    for (const Penalties& p : o.penalties) {
      row.insert(row.end(), {Optional(p.roll), Optional(p.yaw), Optional(p.roll_yaw), Optional(p.dipole_effort)});
    }
    table.AddRow(row);
  }

  JsonWriter& j = run.results;
  j.String("scenario", scenario_path);
  j.Number("duration_s", orbits[0].config.duration_s);
  j.Number("step_s", orbits[0].config.step_s);
  j.Integer("runs", static_cast<long long>(runs.size()));
  j.Integer("seeds", seeds);
  j.Integer("first_seed", first_seed);
  j.Numbers("misalignment_pattern", {pattern[0], pattern[1], pattern[2]});
  j.String("penalty_definition", "100 (E_loop - E_igrf) / E_igrf of the applied roll+yaw effort, per run; "
                                 "distributions over the seeds whose loops both finished");
  j.String("crossing_definition", "per orbit and swept key, the first swept value at which the mag loop is worse "
                                  "than the dipole loop; null: never within the swept values. "
                                  "mag_worse_than_dipole_from: fewer converged runs, or as many and a larger median "
                                  "|roll+yaw penalty| against igrf. mag_torque_error_above_dipole_from: a larger median "
                                  "torque error integral (|tau_applied - T_c| dt)");
  j.BeginArray("orbits");
  std::size_t i = 0;
  for (std::size_t o = 0; o < orbits.size(); ++o) {
    j.BeginObject();
    j.String("name", orbits[o].name);
    j.Number("inclination_deg", orbits[o].inclination_deg);
    j.BeginArray("sweeps");
    for (std::size_t k = 0; k < kSwept.size(); ++k) {
      j.BeginObject();
      j.String("swept", kSwept[k]);
      double mag_worse_from = std::nan(""), torque_error_above_from = std::nan("");
      j.BeginArray("values");
      for (double v : values[k]) {
        std::vector<const RunOutcome*> group;
        for (int s = 0; s < seeds; ++s) group.push_back(&outcomes[i++]);
        j.BeginObject();
        j.Number("value", v);
        const GroupMedians g = WriteGroup(j, group);
        const bool worse = g.converged[2] < g.converged[0] ||
                           (g.converged[2] == g.converged[0] && g.abs_penalty_percent[1] > g.abs_penalty_percent[0]);
        if (worse && std::isnan(mag_worse_from)) mag_worse_from = v;
        if (g.torque_error_Nms[2] > g.torque_error_Nms[0] && std::isnan(torque_error_above_from)) torque_error_above_from = v;
        j.EndObject();
      }
      j.EndArray();
      j.Number("mag_worse_than_dipole_from", mag_worse_from);
      j.Number("mag_torque_error_above_dipole_from", torque_error_above_from);
      j.EndObject();
    }
    j.EndArray();
    j.EndObject();
  }
  j.EndArray();
}

}  // namespace magsim
