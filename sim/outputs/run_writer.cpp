#include "run_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <optional>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "core/input_file.hpp"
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
    try {  // regular files only, and only their first bytes: a carried FIFO or a huge file is no log
      if (ReadInputFileHead(p.string(), header.size(), "loop log") == header) logs.push_back(p.string());
    } catch (const InputError&) {
    }
  }
  return logs;
}

// An angle [rad] in degrees, `width` wide with its degree sign; "-" when it was not measured (a stopped loop).
std::string Angle(double rad, int width) {
  char text[48];
  if (std::isfinite(rad)) {
    std::snprintf(text, sizeof text, "%*.3f°", width, rad * kRadToDeg);
  } else {
    std::snprintf(text, sizeof text, "%*s", width + 1, "-");
  }
  return text;
}

// "%.*g" of a value, "-" where it does not exist (NaN).
std::string Maybe(double value, int digits = 5) {
  if (!std::isfinite(value)) return "-";
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

// The figures of the pointing tolerance, the peaks and the saturation times, one line per loop,
// and for every stopped loop when and why.
void PrintSettleTable(const ScenarioConfig& c, const RunSummary& s, std::ostream& out) {
  char line[320];
  std::snprintf(line, sizeof line, "\npointing within %g°: %-10s %10s %10s %11s %11s %19s %11s %11s %11s\n",
                c.metrics.convergence_tolerance_rad * kRadToDeg, "", "settle [s]", "in tol [%]", "max after°",
                "rms after°", "peak m cmd/app A·m²", "peak h N·m·s", "rod sat [s]", "whl sat [s]");
  out << line;
  for (const LoopMetrics& L : s.loops) {
    const std::string peaks = Maybe(L.peak_dipole_commanded_Am2, 4) + "/" + Maybe(L.peak_dipole_applied_Am2, 4);
    std::snprintf(line, sizeof line, "%-10s %20s %10s %10s %11s %11s %19s %11s %11s %11s\n", L.name.c_str(), "",
                  Maybe(L.settle_time_s, 6).c_str(), Maybe(100.0 * L.time_in_tolerance_fraction, 4).c_str(),
                  Maybe(L.max_error_after_settle_rad * kRadToDeg, 3).c_str(),
                  Maybe(L.rms_error_after_settle_rad * kRadToDeg, 3).c_str(), peaks.c_str(),
                  Maybe(L.peak_wheel_momentum_Nms, 4).c_str(), Maybe(L.rod_saturated_time_s, 6).c_str(),
                  Maybe(L.wheel_saturated_time_s, 6).c_str());
    out << line;
  }
  for (const LoopMetrics& L : s.loops) {
    if (std::isfinite(L.stopped_at_s)) {
      out << L.name << " stopped at t = " << FormatDouble(L.stopped_at_s) << " s (" << L.status << "): " << L.message
          << "; its final values are not measured\n";
    }
  }
}

// With modes: each loop's applied effort per mode.
void PrintModeEfforts(const RunSummary& s, std::ostream& out) {
  char line[256];
  for (const LoopMetrics& L : s.loops) {
    for (const ModeEffort& e : L.mode_efforts) {
      std::snprintf(line, sizeof line, "%s %-10s %-10s %9.6g s: effort [N·m·s] %.5g %.5g %.5g, dipole %.5g A·m²s, wheel %.5g N·m·s\n",
                    &L == &s.loops.front() && &e == &L.mode_efforts.front() ? "\neffort by mode" : "              ",
                    L.name.c_str(), e.mode.c_str(), e.active_time_s, e.effort_applied_Nms.x(), e.effort_applied_Nms.y(),
                    e.effort_applied_Nms.z(), e.dipole_effort_Am2s, e.wheel_effort_Nms);
      out << line;
    }
  }
}

void PrintPenaltyLine(const char* lead, const std::string& what, const std::string& against, const Penalties& p,
                      std::ostream& out) {
  if (!p.available) {
    out << lead << what << " vs " << against << ": " << p.note << '\n';
    return;
  }
  const auto pct = [](double v) {  // undefined (a reference effort of 0, e.g. the ideal loop's dipole): n/a
    if (!std::isfinite(v)) return std::string("n/a");
    char text[48];
    std::snprintf(text, sizeof text, "%+.1f %%", v);
    return std::string(text);
  };
  out << lead << what << " vs " << against << " (applied effort): roll " << pct(p.roll) << ", yaw " << pct(p.yaw)
      << ", roll+yaw " << pct(p.roll_yaw) << "; dipole effort " << pct(p.dipole_effort) << ", dipole energy "
      << pct(p.dipole_energy) << '\n';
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
  // A link, FIFO or directory the user left under one of these names is refused before the run.
  std::vector<std::string> written = log_names;
  written.insert(written.end(), {"summary.json", "summary.csv"});
  staged.RefuseForeignEntries(written);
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
  RunSummary summary = [&] {
    const SafePointPhase loop;  // a signal stops the loop at its next progress point
    return RunClosedLoop(config, sink, on_progress);
  }();
  // A signal after the last progress point; from here on one kills at once, removing the staging
  // directory and the temporaries.
  ThrowIfInterrupted("stopped at the end of the run; no output written");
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
    std::snprintf(line, sizeof line, "%-10s %12.5g %12.5g %12.5g %13.5g %s %s %9s %10s\n", L.name.c_str(),
                  L.effort_applied_Nms.x(), L.effort_applied_Nms.y(), L.effort_applied_Nms.z(), L.dipole_effort_Am2s,
                  Angle(L.final_attitude_rad[0], 10).c_str(), Angle(L.final_attitude_rad[2], 8).c_str(),
                  L.status != "ok" ? L.status.c_str() : L.converged ? "yes" : "NO", sat);
    out << line;
  }
  PrintSettleTable(c, s, out);
  if (!s.loops.empty() && !s.loops.front().disturbance_torques.empty()) {  // a surface-force disturbance is on
    out << "\ndisturbance torque, RMS / max |T| [N·m]:\n";
    std::snprintf(line, sizeof line, "%-10s", "loop");
    out << line;
    for (const DisturbanceTorqueStats& d : s.loops.front().disturbance_torques) {
      std::snprintf(line, sizeof line, " %21.21s", d.source.c_str());
      out << line;
    }
    out << '\n';
    for (const LoopMetrics& L : s.loops) {
      std::snprintf(line, sizeof line, "%-10s", L.name.c_str());
      out << line;
      for (const DisturbanceTorqueStats& d : L.disturbance_torques) {
        if (d.on) {
          std::snprintf(line, sizeof line, " %10.3g/%10.3g", d.rms_Nm, d.max_Nm);
        } else {
          std::snprintf(line, sizeof line, " %21s", "off");
        }
        out << line;
      }
      out << '\n';
    }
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
    PrintModeEfforts(s, out);
  }
  const auto loop_penalties = ComputeLoopPenalties(s, c.penalty_reference);
  if (loop_penalties.empty()) out << "\npenalty vs " << c.penalty_reference << ": no allocation loop other than the reference\n";
  bool first = true;
  for (const auto& [name, p] : loop_penalties) {
    PrintPenaltyLine(first ? "\npenalty of the " : "penalty of the ", name + " model", c.penalty_reference, p, out);
    first = false;
  }
  const std::string ideal = IdealLoopName(s);
  for (const auto& [name, p] : ComputeIdealPenalties(s)) {
    PrintPenaltyLine("penalty of the ", name + " loop", ideal, p, out);
  }
}

}  // namespace magsim
