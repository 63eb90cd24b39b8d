#include "run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>

#include "core/constants.hpp"
#include "sim/config/json_echo.hpp"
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

}  // namespace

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

Penalties ComputePenalties(const RunSummary& s) { return ComputePenalty(s, "dipole", "igrf"); }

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

// The members of one penalty object: a note when it was not computed, then the five penalties.
void WritePenaltyMembers(JsonWriter& j, const Penalties& p) {
  if (!p.available) j.String("note", p.note);
  j.Number("roll", p.roll);
  j.Number("yaw", p.yaw);
  j.Number("roll_yaw", p.roll_yaw);
  j.Number("dipole_effort", p.dipole_effort);
  j.Number("dipole_energy", p.dipole_energy);
}

}  // namespace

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
    j.Integer("wheel_saturated_steps", L.wheel_saturated_steps);
    j.Integer("near_singular_steps", L.near_singular_steps);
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
    }
    j.EndObject();
  }
  j.EndArray();
  const Penalties p = ComputePenalties(s);
  j.BeginObject("penalty_percent");
  j.String("definition", "100 (E_dipole - E_igrf) / E_igrf of the applied effort integrals");
  WritePenaltyMembers(j, p);
  j.EndObject();
  j.BeginObject("penalties");
  j.String("reference", c.penalty_reference);
  j.String("definition", "per allocation loop: 100 (E_loop - E_reference) / E_reference of the applied effort integrals");
  j.BeginArray("loops");
  for (const auto& [name, lp] : ComputeLoopPenalties(s, c.penalty_reference)) {
    j.BeginObject();
    j.String("name", name);
    WritePenaltyMembers(j, lp);
    j.EndObject();
  }
  j.EndArray();
  j.EndObject();
  WriteScenarioJson(j, c, s.truth_label, s.truth_model_file, s.bdot_gain_resolved);
  j.EndObject();
  j.End();
}

void WriteSummaryCsv(const RunSummary& s, std::ostream& out) {
  out << "loop,status,converged,final_roll_deg,final_pitch_deg,final_yaw_deg,settling_time_s,"
         "effort_cmd_x_Nms,effort_cmd_y_Nms,effort_cmd_z_Nms,effort_x_Nms,effort_y_Nms,effort_z_Nms,"
         "dipole_effort_Am2s,dipole_energy_A2m4s,wheel_effort_Nms,max_dipole_Am2,rod_saturated_steps,"
         "wheel_saturated_steps,near_singular_steps\n";
  for (const LoopMetrics& L : s.loops) {
    std::vector<CsvCell> row = {L.name, L.status, L.converged ? "true" : "false"};
    for (double v : Degrees(L.final_attitude_rad)) row.emplace_back(v);
    row.emplace_back(L.settling_time_s);  // empty when it never settled
    for (double v : Vec(L.effort_commanded_Nms)) row.emplace_back(v);
    for (double v : Vec(L.effort_applied_Nms)) row.emplace_back(v);
    for (double v : {L.dipole_effort_Am2s, L.dipole_energy_A2m4s, L.wheel_effort_Nms, L.max_dipole_Am2}) row.emplace_back(v);
    for (long long n : {L.rod_saturated_steps, L.wheel_saturated_steps, L.near_singular_steps}) row.emplace_back(n);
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
