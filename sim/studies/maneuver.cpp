// Study `maneuver` (paper Figs. 15-16): the closed-loop maneuver of a `magsim run` scenario
// (configs/paper_maneuver.yaml) with its three loops; roll and yaw responses and the cumulative
// applied control effort ∫|τ_i| dt of each loop, and the penalty of the dipole loop against the
// igrf loop (docs/conventions.md "Closed loop").
#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {

void RunManeuver(StudyRun& run) {
  YamlReader& r = run.config;
  const std::string scenario_path = r.String("scenario", "configs/paper_maneuver.yaml");
  const double duration_s = r.Number("duration_s", 0.0);  // 0: the scenario's own
  r.Require(std::isfinite(duration_s) && duration_s >= 0.0, "duration_s", "must be ≥ 0 (0 = the scenario's duration)");
  const double row_interval_s = ReadBounded(r, "row_interval_s", 10.0, 0.0, 1e6);
  r.RejectUnknownKeys();
  std::vector<std::string> sets;
  if (duration_s > 0.0) sets.push_back("duration_s=" + std::to_string(duration_s));
  ScenarioConfig config = LoadScenarioConfig(scenario_path, sets);
  config.log_interval_s = config.step_s;  // every step reaches the sink: the effort sums are exact
  const long long row_every = std::max(1LL, std::llround(row_interval_s / config.step_s));

  const std::size_t loops = config.loops.size();
  std::vector<std::string> columns = {"time_s"};
  for (const LoopConfig& l : config.loops) {
    for (const char* c : {"_roll_deg", "_yaw_deg", "_effort_roll_Nms", "_effort_yaw_Nms"}) columns.push_back(l.name + c);
  }
  CsvTable& table = run.output.Table("responses.csv", columns);
  std::vector<Eigen::Vector3d> effort(loops, Eigen::Vector3d::Zero());
  std::vector<CsvCell> row;
  long long sample = 0;
  const LoopColumns col = LoopLogColumns(config);
  const RunSummary summary = RunClosedLoop(config, [&](std::size_t i, LogRow s) {
    if (i == 0) row = {s[col.time]};
    row.insert(row.end(), {s[col.attitude] * kRadToDeg, s[col.attitude + 2] * kRadToDeg, effort[i].x(), effort[i].z()});
    const Eigen::Vector3d T_applied_B_Nm(s[col.T_applied], s[col.T_applied + 1], s[col.T_applied + 2]);
    effort[i] += T_applied_B_Nm.cwiseAbs() * config.step_s;  // held over the next step
    if (i + 1 == loops) {
      if (sample % row_every == 0) table.AddRow(row);
      ++sample;
    }
  });
  const Penalties p = HeadlinePenalty(summary, config.penalty_reference).second;
  run.results.String("scenario", scenario_path);
  run.results.Number("duration_s", config.duration_s);
  run.results.Number("step_s", config.step_s);
  run.results.BeginArray("loops");
  for (const LoopMetrics& m : summary.loops) {
    run.results.BeginObject();
    run.results.String("name", m.name);
    run.results.String("status", m.status);
    run.results.Bool("converged", m.converged);
    run.results.Numbers("final_attitude_deg", {m.final_attitude_rad[0] * kRadToDeg, m.final_attitude_rad[1] * kRadToDeg,
                                               m.final_attitude_rad[2] * kRadToDeg});
    run.results.Numbers("effort_applied_Nms", {m.effort_applied_Nms.x(), m.effort_applied_Nms.y(), m.effort_applied_Nms.z()});
    run.results.Number("dipole_effort_Am2s", m.dipole_effort_Am2s);
    run.results.EndObject();
  }
  run.results.EndArray();
  run.results.BeginObject("penalty_percent");
  run.results.Bool("available", p.available);
  run.results.Number("roll", p.roll);
  run.results.Number("yaw", p.yaw);
  run.results.Number("roll_yaw", p.roll_yaw);
  run.results.Number("dipole_effort", p.dipole_effort);
  run.results.Number("dipole_energy", p.dipole_energy);
  run.results.EndObject();
}

}  // namespace magsim
