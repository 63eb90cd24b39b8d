#include "run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>

#include "core/constants.hpp"
#include "sim/config/json_echo.hpp"
#include "dynamics/disturbances/disturbance.hpp"
#include "sim/io/csv.hpp"
#include "sim/io/json_writer.hpp"
#include "sim/io/version.hpp"

namespace magsim {
namespace {

const LoopMetrics* FindLoop(const RunSummary& s, const std::string& name) {
  for (const auto& L : s.loops) {
    if (L.name == name) return &L;
  }
  return nullptr;
}

std::vector<double> Degrees(const std::array<double, 3>& rad) {
  return {rad[0] * kRadToDeg, rad[1] * kRadToDeg, rad[2] * kRadToDeg};
}
std::vector<double> Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The log-column stem of a disturbance source (kDisturbances: "gravity_gradient" → "gg").
std::string DisturbanceColumn(const std::string& source) {
  for (const DisturbanceEntry& d : kDisturbances) {
    if (d.name == source) return std::string(d.column);
  }
  return source;  // unreachable: the statistics are made from the registry's entries
}

}  // namespace

std::array<double, kSettleCsvColumns.size()> SettleValues(const LoopMetrics& L) {
  return {L.stopped_at_s,
          L.settle_time_s,
          L.time_in_tolerance_fraction,
          L.max_error_after_settle_rad * kRadToDeg,
          L.rms_error_after_settle_rad * kRadToDeg,
          L.peak_dipole_commanded_Am2,
          L.peak_dipole_applied_Am2,
          L.rod_saturated_time_s,
          L.peak_wheel_momentum_Nms,
          L.wheel_saturated_time_s};
}

std::array<double, kModeEffortCsvColumns.size()> ModeEffortValues(const ModeEffort& e) {
  return {e.active_time_s,      e.effort_applied_Nms.x(), e.effort_applied_Nms.y(), e.effort_applied_Nms.z(),
          e.dipole_effort_Am2s, e.dipole_energy_A2m4s,    e.wheel_effort_Nms};
}

std::string LoopCsvHeaderPrefix() {
  LogLayout layout;
  DeclareLoopColumns(layout, false, {});
  std::string header = layout.Header();
  header.pop_back();  // the '\n'
  return header;
}

LoopCsvWriter::LoopCsvWriter(const std::string& path, const LogLayout& layout, int digits)
    : file_(path), layout_(layout), digits_(digits) {
  for (const LogColumn& c : layout_.numeric()) scales_.push_back(c.scale);
  scaled_.resize(scales_.size());
  std::size_t longest_text = 0;
  for (const std::string& v : layout_.text_values()) longest_text = std::max(longest_text, v.size() + 1);
  max_row_bytes_ = scales_.size() * (kMaxGeneralChars + 1) + 1 + longest_text;  // FormatGeneralRow's room
}

void LoopCsvWriter::StartBuffer() {
  // Allocated on first use, that is on the writer thread of AsyncLoopLogs, which then also takes
  // the page faults of first touching it.
  const std::string header = layout_.Header();
  buffer_.resize(std::max(kBufferBytes, header.size() + max_row_bytes_));
  std::memcpy(buffer_.data(), header.data(), header.size());
  used_ = header.size();
}

void LoopCsvWriter::Write(LogRow row) {
  const std::size_t n = scales_.size();
  for (std::size_t i = 0; i < n; ++i) scaled_[i] = row[i] * scales_[i];
  // Formatted straight into the byte buffer (no std::string appends): the text of the logs is the
  // writer thread's whole job, and appends cost as much as the formatting.
  if (buffer_.empty()) StartBuffer();
  if (used_ + max_row_bytes_ > buffer_.size()) Flush();
  char* end = FormatGeneralRow(buffer_.data() + used_, std::span<const double>(scaled_.data(), n), digits_);
  if (layout_.has_text()) {  // the text column last: replace the row's '\n'
    const std::string& text = layout_.text_values()[static_cast<std::size_t>(row[n])];
    end[-1] = ',';
    std::memcpy(end, text.data(), text.size());
    end += text.size();
    *end++ = '\n';
  }
  used_ = static_cast<std::size_t>(end - buffer_.data());
}

void LoopCsvWriter::Flush() {
  file_.stream().write(buffer_.data(), static_cast<std::streamsize>(used_));
  used_ = 0;
}

void LoopCsvWriter::Commit() {
  if (buffer_.empty()) StartBuffer();  // a log without rows still has its header
  Flush();
  file_.Commit();
}

Penalties ComputePenalty(const RunSummary& s, const std::string& loop, const std::string& reference) {
  Penalties p;
  const LoopMetrics* d = FindLoop(s, loop);
  const LoopMetrics* r = FindLoop(s, reference);
  if (!d || !r) {
    p.note = "no loops named " + loop + " and " + reference;
    return p;
  }
  if (d->status != "ok" || r->status != "ok") {
    // A diverged loop's integrals measure the divergence, not the field model: no penalty.
    p.note = "not computed: loop " + (d->status != "ok" ? d->name : r->name) + " is " +
             (d->status != "ok" ? d->status : r->status);
    return p;
  }
  p.available = true;
  p.roll = PenaltyPercent(d->effort_applied_Nms.x(), r->effort_applied_Nms.x());
  p.yaw = PenaltyPercent(d->effort_applied_Nms.z(), r->effort_applied_Nms.z());
  p.roll_yaw = PenaltyPercent(d->effort_applied_Nms.x() + d->effort_applied_Nms.z(),
                              r->effort_applied_Nms.x() + r->effort_applied_Nms.z());
  p.dipole_effort = PenaltyPercent(d->dipole_effort_Am2s, r->dipole_effort_Am2s);
  p.dipole_energy = PenaltyPercent(d->dipole_energy_A2m4s, r->dipole_energy_A2m4s);
  return p;
}

std::pair<std::string, Penalties> HeadlinePenalty(const RunSummary& s, const std::string& reference) {
  auto all = ComputeLoopPenalties(s, reference);
  if (!all.empty()) return all.front();
  Penalties none;
  none.note = "no allocation loop other than the reference " + reference;
  return {"", none};
}

std::string IdealLoopName(const RunSummary& s) {
  for (const LoopMetrics& L : s.loops) {
    if (L.field_source.empty()) return L.name;
  }
  return "";
}

std::vector<std::pair<std::string, Penalties>> ComputeIdealPenalties(const RunSummary& s) {
  std::vector<std::pair<std::string, Penalties>> out;
  const std::string ideal = IdealLoopName(s);
  if (ideal.empty()) return out;
  for (const LoopMetrics& L : s.loops) {
    if (!L.field_source.empty()) out.emplace_back(L.name, ComputePenalty(s, L.name, ideal));
  }
  return out;
}

std::vector<std::pair<std::string, Penalties>> ComputeLoopPenalties(const RunSummary& s, const std::string& reference) {
  std::vector<std::pair<std::string, Penalties>> out;
  for (const LoopMetrics& L : s.loops) {
    if (L.field_source.empty() || L.name == reference) continue;  // ideal loops and the reference itself
    out.emplace_back(L.name, ComputePenalty(s, L.name, reference));
  }
  return out;
}

namespace {

// The members summary.json and `run --check` both start with.
void WriteRunHeaderJson(JsonWriter& j, const ScenarioConfig& c, long long steps) {
  j.String("magsim_version", kMagsimVersion);
  j.String("config_file", c.source_file);
  j.Integer("steps", steps);
}

// What the configuration resolved to (summary.json and `run --check`): the epoch as a decimal year,
// the control period, the orbit the propagator flies, the model files and the B-dot gain.
void WriteResolvedJson(JsonWriter& j, const ScenarioConfig& c, const std::string& truth_label,
                       const std::string& truth_model_file, double bdot_gain_resolved) {
  j.BeginObject("resolved");
  j.String("epoch_utc", FormatUtcIso8601(c.epoch));
  j.Number("epoch_decimal_year", DecimalYear(c.epoch));
  j.Number("control_period_s", c.ControlPeriod_s());
  j.BeginObject("orbit");
  const OrbitConfig& o = c.orbit;
  if (o.type == OrbitType::kKeplerian) {
    const KeplerianElements& k = o.elements;
    j.Number("semi_major_axis_km", k.semi_major_axis_m / 1000.0);
    j.Number("perigee_altitude_km", (k.semi_major_axis_m * (1.0 - k.eccentricity) - kOrbitReferenceRadius_m) / 1000.0);
    j.Number("inclination_deg", k.inclination_rad * kRadToDeg);
    j.Number("true_anomaly_deg", k.true_anomaly_rad * kRadToDeg);
  } else if (o.type == OrbitType::kTle) {
    j.String("tle_name", o.tle.name);
    j.String("tle_line1", o.tle.line1);
    j.String("tle_line2", o.tle.line2);
    j.String("tle_epoch_utc", FormatUtcIso8601(o.tle.epoch));
    j.Number("inclination_deg", o.tle.inclination_deg);
    j.Number("eccentricity", o.tle.eccentricity);
    j.Number("mean_motion_rev_day", o.tle.mean_motion_rev_day);
  } else {
    j.Number("altitude_km", o.circular.altitude_m / 1000.0);
    j.Number("inclination_deg", o.circular.inclination_rad * kRadToDeg);
  }
  j.EndObject();
  j.String("truth_model", truth_label);
  j.String("truth_model_file", truth_model_file);
  if (c.flight.bdot) {
    j.Number("bdot_gain", bdot_gain_resolved);
    j.String("bdot_gain_unit", c.flight.bdot->variant == BdotVariant::kClassic ? "A m^2 s/T"
                               : c.flight.bdot->variant == BdotVariant::kNormalized ? "N m s" : "");
  }
  j.EndObject();
}

// The configuration as read (the reader's keys and units, every default: `magsim run` of the YAML
// with the same members reproduces the run), then what it resolved to.
void WriteScenarioJson(JsonWriter& j, const ScenarioConfig& c, const std::string& truth_label,
                       const std::string& truth_model_file, double bdot_gain_resolved) {
  j.BeginObject("scenario");
  ScenarioConfig echoed = c;  // Describe takes the fields by reference; the echo only reads them
  config::JsonEcho::Members(j, echoed);
  j.EndObject();
  WriteResolvedJson(j, c, truth_label, truth_model_file, bdot_gain_resolved);
}

}  // namespace

namespace {

// The figures of the pointing tolerance, the peaks and the saturation times (docs/outputs.md), and
// when the loop stopped (null: it ran to the end).
void WriteSettleJson(JsonWriter& j, const LoopMetrics& L) {
  const auto values = SettleValues(L);
  for (std::size_t i = 0; i < values.size(); ++i) j.Number(kSettleCsvColumns[i], values[i]);
}

// The members of one penalty object: a note when it was not computed, then the five penalties.
void WritePenaltyMembers(JsonWriter& j, const Penalties& p) {
  if (!p.available) j.String("note", p.note);
  j.Number("roll", p.roll);
  j.Number("yaw", p.yaw);
  j.Number("roll_yaw", p.roll_yaw);
  j.Number("dipole_effort", p.dipole_effort);
  j.Number("dipole_energy", p.dipole_energy);
}

// `loops`: per loop its name and penalty members.
void WritePenaltyList(JsonWriter& j, const std::vector<std::pair<std::string, Penalties>>& penalties) {
  j.BeginArray("loops");
  for (const auto& [name, p] : penalties) {
    j.BeginObject();
    j.String("name", name);
    WritePenaltyMembers(j, p);
    j.EndObject();
  }
  j.EndArray();
}

}  // namespace

// The determination error of a loop that estimates its attitude from vectors (estimation_metrics.hpp).
void WriteDeterminationJson(JsonWriter& j, const EstimationMetrics& e) {
  j.BeginObject("determination");
  j.String("definition", "attitude error |δθ| of the on-board estimate against the truth at control samples; "
                         "sunlit ν ≥ 0.5, eclipse ν < 0.5; NEES band: 95 % of χ² with 3 dof");
  j.Number("rms_deg", e.whole.Rms_rad() * kRadToDeg);
  j.Number("max_deg", e.whole.Max_rad() * kRadToDeg);
  j.Number("sunlit_rms_deg", e.sunlit.Rms_rad() * kRadToDeg);
  j.Number("sunlit_max_deg", e.sunlit.Max_rad() * kRadToDeg);
  j.Number("eclipse_rms_deg", e.eclipse.Rms_rad() * kRadToDeg);
  j.Number("eclipse_max_deg", e.eclipse.Max_rad() * kRadToDeg);
  j.Number("rate_error_rms_deg_s", e.rate.Rms_rad() * kRadToDeg);
  j.Integer("samples", e.whole.samples);
  j.Integer("sunlit_samples", e.sunlit.samples);
  j.Integer("nees_samples", e.nees_samples);
  j.Number("nees_mean", e.NeesMean());
  j.Number("nees_in_band_fraction", e.NeesInBandFraction());
  j.EndObject();
}

void WriteSummaryJson(const ScenarioConfig& c, const RunSummary& s, std::ostream& out) {
  JsonWriter j(out);
  j.BeginObject();
  WriteRunHeaderJson(j, c, s.steps);
  j.Number("wall_time_s", s.wall_time_s);
  j.BeginArray("loops");
  for (const LoopMetrics& L : s.loops) {
    j.BeginObject();
    j.String("name", L.name);
    j.String("model", L.model_label);
    j.String("model_file", L.model_file);
    j.String("field", L.field_source.empty() ? "none (ideal)" : L.field_source);
    j.String("status", L.status);
    j.String("message", L.message);
    j.Numbers("final_attitude_deg", Degrees(L.final_attitude_rad));
    j.Numbers("final_error_deg", Degrees(L.final_error_rad));
    j.Bool("converged", L.converged);
    j.Number("settling_time_s", L.settling_time_s);
    j.Numbers("effort_commanded_Nms", Vec(L.effort_commanded_Nms));
    j.Numbers("effort_applied_Nms", Vec(L.effort_applied_Nms));
    j.Number("dipole_effort_Am2s", L.dipole_effort_Am2s);
    j.Number("dipole_energy_A2m4s", L.dipole_energy_A2m4s);
    j.Number("wheel_effort_Nms", L.wheel_effort_Nms);
    j.Number("max_dipole_Am2", L.max_dipole_Am2);
    j.Number("final_wheel_momentum_Nms", L.final_wheel_momentum_Nms);
    j.Integer("rod_saturated_steps", L.rod_saturated_steps);
    if (L.has_wheel) {
      j.Integer("wheel_saturated_steps", L.wheel_saturated_steps);
    } else {
      j.Number("wheel_saturated_steps", std::nan(""));  // null: there is no wheel
    }
    j.Integer("near_singular_steps", L.near_singular_steps);
    if (!L.disturbance_torques.empty()) {  // a run with a surface-force disturbance
      j.BeginArray("disturbance_torques");
      for (const DisturbanceTorqueStats& d : L.disturbance_torques) {
        j.BeginObject();
        j.String("source", d.source);
        j.Bool("on", d.on);
        j.Number("rms_Nm", d.rms_Nm);  // sqrt(∫|T|² dt / ∫dt), body axes
        j.Number("max_Nm", d.max_Nm);
        j.EndObject();
      }
      j.EndArray();
    }
    WriteSettleJson(j, L);
    if (!c.flight.modes.empty()) {
      j.BeginArray("modes");
      for (const ModeInterval& m : L.modes) {
        j.BeginObject();
        j.String("mode", c.flight.modes[m.mode].name);
        j.Number("start_s", m.start_s);
        j.Number("end_s", m.end_s);  // null: still active at the end of the run
        j.EndObject();
      }
      j.EndArray();
      j.Number("detumble_time_s", L.detumble_time_s);  // null: the first bdot mode never ended (or none)
      j.BeginArray("mode_efforts");
      for (const ModeEffort& e : L.mode_efforts) {
        j.BeginObject();
        j.String("mode", e.mode);
        j.Number("active_time_s", e.active_time_s);
        j.Numbers("effort_applied_Nms", Vec(e.effort_applied_Nms));
        j.Number("dipole_effort_Am2s", e.dipole_effort_Am2s);
        j.Number("dipole_energy_A2m4s", e.dipole_energy_A2m4s);
        j.Number("wheel_effort_Nms", e.wheel_effort_Nms);
        j.EndObject();
      }
      j.EndArray();
    }
    if (L.estimation) WriteDeterminationJson(j, *L.estimation);
    j.EndObject();
  }
  j.EndArray();
  const auto [headline, p] = HeadlinePenalty(s, c.penalty_reference);
  j.BeginObject("penalty_percent");
  j.String("definition", "100 (E_" + (headline.empty() ? std::string("loop") : headline) + " - E_" + c.penalty_reference + ") / E_" +
                             c.penalty_reference + " of the applied effort integrals");
  WritePenaltyMembers(j, p);
  j.EndObject();
  j.BeginObject("penalties");
  j.String("reference", c.penalty_reference);
  j.String("definition", "per allocation loop: 100 (E_loop - E_reference) / E_reference of the applied effort integrals");
  WritePenaltyList(j, ComputeLoopPenalties(s, c.penalty_reference));
  j.EndObject();
  const std::string ideal = IdealLoopName(s);
  if (!ideal.empty()) {
    j.BeginObject("penalties_vs_ideal");
    j.String("ideal", ideal);
    j.String("definition", "per allocation loop: 100 (E_loop - E_ideal) / E_ideal of the applied effort integrals "
                           "(the ideal loop has no rods: its dipole penalties are null)");
    WritePenaltyList(j, ComputeIdealPenalties(s));
    j.EndObject();
  }
  WriteScenarioJson(j, c, s.truth_label, s.truth_model_file, s.bdot_gain_resolved);
  j.EndObject();
  j.End();
}

void WriteSummaryCsv(const RunSummary& s, std::ostream& out) {
  out << "loop,status,converged,final_roll_deg,final_pitch_deg,final_yaw_deg,settling_time_s,"
         "effort_cmd_x_Nms,effort_cmd_y_Nms,effort_cmd_z_Nms,effort_x_Nms,effort_y_Nms,effort_z_Nms,"
         "dipole_effort_Am2s,dipole_energy_A2m4s,wheel_effort_Nms,max_dipole_Am2,rod_saturated_steps,"
         "wheel_saturated_steps,near_singular_steps";
  for (const char* column : kSettleCsvColumns) out << ',' << column;
  // With modes, each mode's effort integrals (every loop flies the same mode list).
  const std::vector<ModeEffort> no_modes;
  const std::vector<ModeEffort>& modes = s.loops.empty() ? no_modes : s.loops.front().mode_efforts;
  for (const ModeEffort& e : modes) {
    for (const char* column : kModeEffortCsvColumns) out << ',' << e.mode << '_' << column;
  }
  // The determination columns only when the loops determine their attitude (the choice is per run).
  const bool determination = !s.loops.empty() && s.loops.front().estimation.has_value();
  if (determination) {
    out << ",determination_rms_deg,determination_max_deg,sunlit_rms_deg,sunlit_max_deg,eclipse_rms_deg,"
           "eclipse_max_deg,rate_error_rms_deg_s,nees_in_band_fraction";
  }
  // The per-source disturbance statistics only when a surface force is on (summary.json's
  // disturbance_torques, named like the log columns: T_gg_rms_Nm, T_gg_max_Nm, …).
  const std::vector<DisturbanceTorqueStats> no_sources;
  const std::vector<DisturbanceTorqueStats>& sources = s.loops.empty() ? no_sources : s.loops.front().disturbance_torques;
  for (const DisturbanceTorqueStats& d : sources) {
    const std::string prefix = "T_" + DisturbanceColumn(d.source);
    out << ',' << prefix << "_rms_Nm," << prefix << "_max_Nm";
  }
  out << "\n";
  for (const LoopMetrics& L : s.loops) {
    std::vector<CsvCell> row = {L.name, L.status, L.converged ? "true" : "false"};
    for (double v : Degrees(L.final_attitude_rad)) row.emplace_back(v);  // empty for a stopped loop
    row.emplace_back(L.settling_time_s);  // empty when it never settled
    for (double v : Vec(L.effort_commanded_Nms)) row.emplace_back(v);
    for (double v : Vec(L.effort_applied_Nms)) row.emplace_back(v);
    for (double v : {L.dipole_effort_Am2s, L.dipole_energy_A2m4s, L.wheel_effort_Nms, L.max_dipole_Am2}) row.emplace_back(v);
    row.emplace_back(L.rod_saturated_steps);
    row.push_back(L.has_wheel ? CsvCell(L.wheel_saturated_steps) : CsvCell::Empty());  // empty: no wheel
    row.emplace_back(L.near_singular_steps);
    for (double v : SettleValues(L)) row.emplace_back(v);
    for (const ModeEffort& e : L.mode_efforts) {
      for (double v : ModeEffortValues(e)) row.emplace_back(v);
    }
    if (determination && L.estimation) {
      const EstimationMetrics& e = *L.estimation;
      for (double v : {e.whole.Rms_rad(), e.whole.Max_rad(), e.sunlit.Rms_rad(), e.sunlit.Max_rad(), e.eclipse.Rms_rad(),
                       e.eclipse.Max_rad(), e.rate.Rms_rad()}) {
        row.emplace_back(v * kRadToDeg);  // empty when NaN (no sample in that set)
      }
      row.emplace_back(e.NeesInBandFraction());
    }
    for (const DisturbanceTorqueStats& d : L.disturbance_torques) {
      if (d.on) {
        row.emplace_back(d.rms_Nm);
        row.emplace_back(d.max_Nm);
      } else {  // a source the configuration leaves off has no statistics: blank, not 0
        row.push_back(CsvCell::Empty());
        row.push_back(CsvCell::Empty());
      }
    }
    out << CsvLine(row);
  }
}

void WriteCheckJson(const ScenarioConfig& c, const ScenarioCheck& check, std::ostream& out) {
  JsonWriter j(out);
  j.BeginObject();
  WriteRunHeaderJson(j, c, c.StepCount());
  j.BeginArray("loops");
  for (std::size_t i = 0; i < c.loops.size(); ++i) {
    j.BeginObject();
    j.String("name", c.loops[i].name);
    j.String("model", check.loop_models[i]);
    j.EndObject();
  }
  j.EndArray();
  WriteScenarioJson(j, c, check.truth_label, check.truth_model_file, check.bdot_gain_resolved);
  j.EndObject();
  j.End();
}

}  // namespace magsim
