#include "run_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <optional>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "sim/outputs/async_loop_logs.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/general_format.hpp"
#include "sim/io/interrupt.hpp"
#include "sim/io/output_directory.hpp"
#include "sim/io/progress.hpp"
#include "sim/outputs/run_outputs.hpp"

namespace magsim {
namespace fs = std::filesystem;
namespace {

// The names among `carried` (entries of the previous run's directory that this run did not write)
// that are loop logs, as paths in the final directory. A loop log starts with LoopCsvHeaderPrefix();
// the sensor columns and the flight-mode column only extend that line.
std::vector<std::string> CarriedLoopLogs(const std::string& directory, const std::vector<std::string>& carried) {
  const std::string header = LoopCsvHeaderPrefix();
  std::vector<std::string> logs;
  for (const std::string& name : carried) {
    const fs::path p = fs::path(directory) / name;
    if (p.extension() != ".csv") continue;
    std::ifstream in(p);
    std::string first_line;
    if (std::getline(in, first_line) && first_line.rfind(header, 0) == 0) logs.push_back(p.string());
  }
  return logs;
}

}  // namespace

RunSummary RunAndWrite(const ScenarioConfig& config, const std::string& directory, RunOutputs* outputs,
                       bool show_progress, const RunObservers& observers) {
  // Everything is written into a staging directory that replaces `directory` as a whole at the end
  // (sim/io/output_directory.hpp); a failed or interrupted run leaves the old directory untouched.
  StagedOutputDirectory staged(directory);
  const fs::path stage = staged.path();
  std::vector<std::string> log_names;
  if (config.log_interval_s > 0) {
    for (const auto& loop : config.loops) log_names.push_back(loop.name + ".csv");
  }
  std::vector<std::string> log_paths;
  for (const std::string& name : log_names) log_paths.push_back((stage / name).string());
  std::optional<AsyncLoopLogs> logs;
  SampleSink sink;
  if (!log_paths.empty()) {
    logs.emplace(log_paths, LoopLogLayout(config), config.log_digits);
    sink = [&logs, &observers](std::size_t i, LogRow row) {
      logs->Write(i, row);
      if (observers.rows) observers.rows(i, row);
    };
  }
  // Silent for the first second: the paper maneuver takes ~25 ms, a 10⁷ s run tens of seconds.
  Progress progress("run", "steps", config.StepCount(), show_progress, 1.0);
  const auto on_progress = [&](long long k) {
    progress.Advance(k);
    if (observers.progress) observers.progress(k);
    ThrowIfInterrupted("stopped at t = " + FormatDouble(static_cast<double>(k) * config.step_s) + " s of " +
                       FormatDouble(config.duration_s) + " s; no output written");
  };
  RunSummary summary = RunClosedLoop(config, sink, on_progress);
  progress.Finish(/*always=*/false, config.StepCount());

  // The summaries are written while the log writer drains its last samples; then, everything
  // being complete, the files appear under their names.
  if (logs) logs->Close();
  AtomicOutputFile json((stage / "summary.json").string());
  WriteSummaryJson(config, summary, json.stream());
  AtomicOutputFile csv((stage / "summary.csv").string());
  WriteSummaryCsv(summary, csv.stream());
  AtomicOutputFile scenario((stage / "scenario.yaml").string());
  scenario.stream() << ScenarioYaml(config);
  if (logs) logs->Finish();
  json.Commit();
  csv.Commit();
  scenario.Commit();
  const std::vector<std::string> carried = staged.Commit();
  if (outputs) {
    outputs->files.clear();
    for (const std::string& name : log_names) outputs->files.push_back((fs::path(directory) / name).string());
    outputs->files.push_back((fs::path(directory) / "summary.json").string());
    outputs->files.push_back((fs::path(directory) / "summary.csv").string());
    outputs->files.push_back((fs::path(directory) / "scenario.yaml").string());
    outputs->stale_logs = CarriedLoopLogs(directory, carried);
  }
  return summary;
}

void PrintEffortTable(const ScenarioConfig& c, const RunSummary& s, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "magsim run %s: %s, %.0f s at %g s steps, %lld steps in %.3f s\n",
                c.name.c_str(), FormatUtcIso8601(c.epoch).c_str(), c.duration_s, c.step_s, s.steps, s.wall_time_s);
  out << line;
  const CircularOrbitParameters& circle = c.orbit.circular;
  if (c.orbit.type == OrbitType::kKeplerian) {
    const KeplerianElements& k = c.orbit.elements;
    std::snprintf(line, sizeof line, "orbit keplerian%s a = %.1f km, e = %.4f, i = %.2f deg%s, RAAN %.1f deg; truth %s\n\n",
                  c.orbit.j2 ? "+J2" : "", k.semi_major_axis_m / 1000.0, k.eccentricity, k.inclination_rad * kRadToDeg,
                  c.orbit.sun_synchronous ? " (sun-synchronous)" : "", k.raan_rad * kRadToDeg, s.truth_label.c_str());
  } else if (c.orbit.type == OrbitType::kTle) {
    std::snprintf(line, sizeof line, "orbit TLE %05d \"%.40s\" (SGP4), epoch %s, i = %.2f deg, e = %.5f; truth %s\n\n",
                  c.orbit.tle.catalog_number, c.orbit.tle.name.c_str(), FormatUtcIso8601(c.orbit.tle.epoch).c_str(),
                  c.orbit.tle.inclination_deg, c.orbit.tle.eccentricity, s.truth_label.c_str());
  } else {
    std::snprintf(line, sizeof line, "orbit %.0f km, i = %.2f deg%s, RAAN %.1f deg, u0 %.1f deg; truth %s\n\n",
                  circle.altitude_m / 1000.0, circle.inclination_rad * kRadToDeg,
                  c.orbit.sun_synchronous ? " (sun-synchronous)" : "", circle.raan_rad * kRadToDeg,
                  circle.arg_latitude_rad * kRadToDeg, s.truth_label.c_str());
  }
  out << line;
  std::snprintf(line, sizeof line, "%-10s %12s %12s %12s %13s %11s %9s %9s %10s\n", "loop", "roll [N·m·s]",
                "pitch [N·m·s]", "yaw [N·m·s]", "dipole [A·m²s]", "final roll", "final yaw", "converged",
                "sat/sing");
  out << line;
  for (const LoopMetrics& L : s.loops) {
    char sat[32];
    std::snprintf(sat, sizeof sat, "%lld/%lld", L.rod_saturated_steps, L.near_singular_steps);
    std::snprintf(line, sizeof line, "%-10s %12.5g %12.5g %12.5g %13.5g %10.3f° %8.3f° %9s %10s\n", L.name.c_str(),
                  L.effort_applied_Nms.x(), L.effort_applied_Nms.y(), L.effort_applied_Nms.z(), L.dipole_effort_Am2s,
                  L.final_attitude_rad[0] * kRadToDeg, L.final_attitude_rad[2] * kRadToDeg,
                  L.status != "ok" ? L.status.c_str() : L.converged ? "yes" : "NO", sat);
    out << line;
  }
  if (std::isfinite(s.bdot_gain_resolved) && c.flight.bdot) {
    const BdotConfig& b = *c.flight.bdot;
    std::snprintf(line, sizeof line, "\nB-dot %s gain k = %.6g %s%s\n", std::string(NameOf(b.variant, kBdotVariantNames)).c_str(),
                  s.bdot_gain_resolved, b.variant == BdotVariant::kClassic ? "A·m²·s/T" : "N·m·s",
                  b.gain_avanzini_giulietti ? " (Avanzini–Giulietti k* = 2 n (1 + sin ξ_m) J_min)" : "");
    out << line;
  }
  if (!c.flight.modes.empty()) {
    for (const LoopMetrics& L : s.loops) {
      std::string text = L.name + ":";
      for (const ModeInterval& m : L.modes) {
        text += " " + c.flight.modes[m.mode].name + " " + FormatDouble(m.start_s) + "–" +
                (std::isfinite(m.end_s) ? FormatDouble(m.end_s) : std::string("end")) + " s";
      }
      out << (&L == &s.loops.front() ? "\nmodes " : "      ") << text << '\n';
    }
  }
  const Penalties p = ComputePenalties(s);
  if (p.available) {
    std::snprintf(line, sizeof line,
                  "\npenalty of the dipole model vs igrf (applied effort): roll %+.1f %%, yaw %+.1f %%, "
                  "roll+yaw %+.1f %%; dipole effort %+.1f %%, dipole energy %+.1f %%\n",
                  p.roll, p.yaw, p.roll_yaw, p.dipole_effort, p.dipole_energy);
    out << line;
  } else {
    out << "\npenalty of the dipole model vs igrf: " << p.note << '\n';
  }
}

}  // namespace magsim
