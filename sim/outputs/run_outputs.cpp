#include "run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>

#include "core/constants.hpp"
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

// A configured angle back in degrees as the user wrote it. rad·180/π is often a hair off
// (30° → 29.999999999999996); the shortest decimal of at most 15 digits that converts to the
// same radians (the loader multiplies by kDegToRad) is the value that was configured. Angles that
// were computed, not typed, keep the plain product.
double ConfiguredDegrees(double rad) {
  const double deg = rad * kRadToDeg;
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", deg);
  const double typed = std::strtod(text, nullptr);
  return typed * kDegToRad == rad ? typed : deg;
}
std::vector<double> ConfiguredDegrees(const std::array<double, 3>& rad) {
  return {ConfiguredDegrees(rad[0]), ConfiguredDegrees(rad[1]), ConfiguredDegrees(rad[2])};
}

}  // namespace

std::string LoopCsvHeader(bool sensor_columns) {
  return std::string("time_s,roll_deg,pitch_deg,yaw_deg,w_x_deg_s,w_y_deg_s,w_z_deg_s,"
                     "Tc_x_Nm,Tc_y_Nm,Tc_z_Nm,T_x_Nm,T_y_Nm,T_z_Nm,m_x_Am2,m_z_Am2,tau_wheel_Nm,h_wheel_Nms,"
                     "Bmodel_x_nT,Bmodel_y_nT,Bmodel_z_nT,Btrue_x_nT,Btrue_y_nT,Btrue_z_nT") +
         (sensor_columns ? ",m_y_Am2,Bmeas_x_nT,Bmeas_y_nT,Bmeas_z_nT,roll_est_deg,pitch_est_deg,yaw_est_deg,rods_on" : "") +
         "\n";
}

std::array<double, kLoopCsvColumnsWithSensors> LoopCsvValues(const LoopSample& s) {
  return {s.time_s,
          s.attitude_rad[0] * kRadToDeg,
          s.attitude_rad[1] * kRadToDeg,
          s.attitude_rad[2] * kRadToDeg,
          s.w_BI_B_rad_s.x() * kRadToDeg,
          s.w_BI_B_rad_s.y() * kRadToDeg,
          s.w_BI_B_rad_s.z() * kRadToDeg,
          s.T_commanded_B_Nm.x(),
          s.T_commanded_B_Nm.y(),
          s.T_commanded_B_Nm.z(),
          s.T_applied_B_Nm.x(),
          s.T_applied_B_Nm.y(),
          s.T_applied_B_Nm.z(),
          s.m_B_Am2.x(),
          s.m_B_Am2.z(),
          s.tau_wheel_Nm,
          s.wheel_momentum_Nms,
          s.B_model_B_T.x() * kNanoteslaPerTesla,
          s.B_model_B_T.y() * kNanoteslaPerTesla,
          s.B_model_B_T.z() * kNanoteslaPerTesla,
          s.B_true_B_T.x() * kNanoteslaPerTesla,
          s.B_true_B_T.y() * kNanoteslaPerTesla,
          s.B_true_B_T.z() * kNanoteslaPerTesla,
          s.m_y_B_Am2,
          s.b_meas_B_T.x() * kNanoteslaPerTesla,
          s.b_meas_B_T.y() * kNanoteslaPerTesla,
          s.b_meas_B_T.z() * kNanoteslaPerTesla,
          s.attitude_est_rad.x() * kRadToDeg,
          s.attitude_est_rad.y() * kRadToDeg,
          s.attitude_est_rad.z() * kRadToDeg,
          s.rod_on_fraction};
}

LoopCsvWriter::LoopCsvWriter(const std::string& path, int digits, bool sensor_columns,
                             std::vector<std::string> mode_names)
    : file_(path),
      digits_(digits),
      columns_(sensor_columns ? kLoopCsvColumnsWithSensors : kLoopCsvColumns),
      mode_names_(std::move(mode_names)) {
  for (const std::string& name : mode_names_) max_mode_bytes_ = std::max(max_mode_bytes_, name.size() + 1);
}

void LoopCsvWriter::StartBuffer() {
  // Allocated on first use, that is on the writer thread of AsyncLoopLogs, which then also takes
  // the page faults of first touching it.
  buffer_.resize(kBufferBytes);
  std::string header = LoopCsvHeader(columns_ == kLoopCsvColumnsWithSensors);
  if (!mode_names_.empty()) header.insert(header.size() - 1, ",mode");
  std::memcpy(buffer_.data(), header.data(), header.size());
  used_ = header.size();
}

void LoopCsvWriter::Write(const LoopSample& s) {
  const std::array<double, kLoopCsvColumnsWithSensors> values = LoopCsvValues(s);
  // Formatted straight into the byte buffer (no std::string appends): the text of the logs is the
  // writer thread's whole job, and appends cost as much as the formatting.
  if (buffer_.empty()) StartBuffer();
  if (used_ + kMaxRowBytes + max_mode_bytes_ > buffer_.size()) Flush();
  char* end = FormatGeneralRow(buffer_.data() + used_, std::span<const double>(values.data(), columns_), digits_);
  if (!mode_names_.empty()) {  // the mode's name as the last column: replace the row's '\n'
    const std::string& name = mode_names_[s.mode];
    end[-1] = ',';
    std::memcpy(end, name.data(), name.size());
    end += name.size();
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

// The resolved `orbit` section: the keys of its type.
static void WriteOrbitJson(JsonWriter& j, const OrbitConfig& o) {
  j.BeginObject("orbit");
  j.String("type", o.type);
  if (o.type == "keplerian") {
    const KeplerianElements& k = o.elements;
    j.Number("semi_major_axis_km", k.semi_major_axis_m / 1000.0);
    j.Number("perigee_altitude_km", (k.semi_major_axis_m * (1.0 - k.eccentricity) - kOrbitReferenceRadius_m) / 1000.0);
    j.Number("eccentricity", k.eccentricity);
    j.Bool("sun_synchronous", o.sun_synchronous);
    j.Number("inclination_deg", ConfiguredDegrees(k.inclination_rad));
    j.Number("raan_deg", ConfiguredDegrees(k.raan_rad));
    j.Number("arg_perigee_deg", ConfiguredDegrees(k.arg_perigee_rad));
    if (o.mean_anomaly_given) j.Number("mean_anomaly_deg", ConfiguredDegrees(o.mean_anomaly_rad));
    j.Number("true_anomaly_deg", ConfiguredDegrees(k.true_anomaly_rad));
    j.Bool("j2", o.j2);
  } else if (o.type == "tle") {
    j.String("tle_file", o.tle_file);
    j.String("tle_name", o.tle_name);
    j.String("tle_line1", o.tle.line1);
    j.String("tle_line2", o.tle.line2);
    j.String("tle_epoch_utc", FormatUtcIso8601(o.tle.epoch));
    j.Number("inclination_deg", o.tle.inclination_deg);
    j.Number("eccentricity", o.tle.eccentricity);
    j.Number("mean_motion_rev_day", o.tle.mean_motion_rev_day);
  } else {
    j.Number("altitude_km", o.altitude_m / 1000.0);
    j.Bool("sun_synchronous", o.sun_synchronous);
    j.Number("inclination_deg", ConfiguredDegrees(o.inclination_rad));
    j.Number("raan_deg", ConfiguredDegrees(o.raan_rad));
    j.Number("arg_latitude_deg", ConfiguredDegrees(o.arg_latitude_rad));
    j.Bool("j2_raan_drift", o.j2_raan_drift);
  }
  j.EndObject();
}

// The resolved configuration, as the "scenario" member of the open object.
// Sections `modes`, `bdot`, `unloading` as resolved (absent keys are not echoed, so a run without
// them writes exactly what it wrote before they existed).
void WriteFlightModesJson(JsonWriter& j, const FlightModesConfig& f, double bdot_gain_resolved) {
  if (!f.modes.empty()) {
    j.BeginArray("modes");
    for (const ModeSpec& m : f.modes) {
      j.BeginObject();
      j.String("name", m.name);
      j.String("law", m.law == ModeLaw::kBdot ? "bdot" : "pd");
      if (m.has_rate_exit) {
        j.BeginObject("exit");
        j.Number("rate_below_deg_s", ConfiguredDegrees(m.rate_below_rad_s));
        j.Number("for_s", m.for_s);
        j.String("frame", m.frame == RateFrame::kOrbital ? "orbital" : "inertial");
        j.EndObject();
      }
      if (std::isfinite(m.max_duration_s)) j.Number("max_duration_s", m.max_duration_s);
      j.EndObject();
    }
    j.EndArray();
  }
  if (f.HasBdot()) {
    j.BeginObject("bdot");
    j.String("variant", f.bdot.variant_name);
    if (f.bdot.gain_avanzini_giulietti) {
      j.String("gain", "avanzini_giulietti");
    } else if (f.bdot.variant != BdotVariant::kBangBang) {
      j.Number("gain", f.bdot.gain);
    }
    j.Number("gain_resolved", bdot_gain_resolved);
    j.String("gain_unit", f.bdot.variant == BdotVariant::kClassic ? "A m^2 s/T" : f.bdot.variant == BdotVariant::kNormalized ? "N m s" : "");
    j.EndObject();
  }
  if (f.unloading) {
    j.BeginObject("unloading");
    j.Number("gain_per_s", f.unloading->gain_per_s);
    j.Number("target_momentum_Nms", f.unloading->target_momentum_Nms);
    if (f.unloading->method == UnloadingMethod::kPitchOffset) {  // cross_product echoes as before the key existed
      j.String("method", "pitch_offset");
      j.Number("max_offset_deg", ConfiguredDegrees(f.unloading->max_offset_rad));
    }
    j.EndObject();
  }
}

void WriteScenarioJson(JsonWriter& j, const ScenarioConfig& c, const std::string& truth_label,
                       const std::string& truth_model_file, double bdot_gain_resolved) {
  j.BeginObject("scenario");
  j.String("epoch_utc", FormatUtcIso8601(c.epoch));
  j.Number("epoch_decimal_year", DecimalYear(c.epoch));
  j.Number("duration_s", c.duration_s);
  j.Number("step_s", c.step_s);
  j.Number("control_period_s", c.step_s * c.StepsPerControlSample());
  j.Number("log_interval_s", c.log_interval_s);
  j.Integer("log_digits", c.log_digits);
  WriteOrbitJson(j, c.orbit);
  j.BeginObject("spacecraft");
  j.Numbers("inertia_kgm2", std::vector<double>(c.spacecraft.inertia_kgm2.begin(), c.spacecraft.inertia_kgm2.end()));
  j.Numbers("initial_attitude_deg", ConfiguredDegrees(c.spacecraft.initial_attitude_rad));
  j.Numbers("initial_rate_deg_s", ConfiguredDegrees(c.spacecraft.initial_rate_rad_s));
  j.Number("initial_wheel_momentum_Nms", c.spacecraft.initial_wheel_momentum_Nms);
  j.EndObject();
  j.BeginObject("controller");
  static constexpr const char* kAxes[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    j.BeginObject(kAxes[i]);
    j.Number("P", c.controller.gains[i].P);
    j.Number("D_s", c.controller.gains[i].D_s);
    j.Number("N_rad_s", c.controller.gains[i].N_rad_s);
    j.EndObject();
  }
  j.String("derivative_on", c.controller.derivative_on);
  j.EndObject();
  j.BeginArray("commands");
  for (const auto& cmd : c.commands) {
    j.BeginObject();
    j.Number("time_s", cmd.time_s);
    j.Numbers("attitude_deg", ConfiguredDegrees(cmd.angles_rad));
    j.EndObject();
  }
  j.EndArray();
  j.BeginObject("actuators");
  j.Number("rods_max_dipole_Am2", c.actuators.max_rod_dipole_Am2[0]);
  j.Number("wheel_max_torque_Nm", c.actuators.max_wheel_torque_Nm);
  j.Number("wheel_max_momentum_Nms", c.actuators.max_wheel_momentum_Nms);
  {
    std::string axes;
    static constexpr const char* kAxisNames[3] = {"x", "y", "z"};
    for (std::size_t i = 0; i < 3; ++i) {
      if (c.actuators.rod_axes[i]) axes += std::string(axes.empty() ? "" : ",") + kAxisNames[i];
    }
    j.String("rods_axes", axes);
  }
  j.Numbers("rods_max_dipole_per_axis_Am2",
            std::vector<double>(c.actuators.max_rod_dipole_Am2.begin(), c.actuators.max_rod_dipole_Am2.end()));
  j.Number("rods_resolution_Am2", c.actuators.rod_resolution_Am2);
  j.Number("rods_duty_cycle", c.actuators.rod_duty_cycle);
  j.String("note", "null means unlimited");
  j.EndObject();
  {
    const MagnetometerConfig& m = c.sensors.magnetometer;
    const auto nT = [](double t) { return t * kNanoteslaPerTesla; };
    j.BeginObject("sensors");
    j.BeginObject("magnetometer");
    j.Number("noise_nT", nT(m.noise_T));
    j.Numbers("bias_nT", {nT(m.bias_T[0]), nT(m.bias_T[1]), nT(m.bias_T[2])});
    j.Numbers("misalignment_deg", ConfiguredDegrees(m.misalignment_rad));
    j.Numbers("scale_factor", std::vector<double>(m.scale_factor.begin(), m.scale_factor.end()));
    j.Number("resolution_nT", nT(m.resolution_T));
    j.Number("range_nT", nT(m.range_T));
    std::vector<double> coupling;
    for (double v : m.rod_coupling_T_per_Am2) coupling.push_back(nT(v));
    j.Numbers("rod_coupling_nT_per_Am2", coupling);
    j.EndObject();
    j.BeginObject("attitude");
    j.Number("noise_deg", ConfiguredDegrees(c.sensors.attitude.noise_rad));
    j.EndObject();
    j.EndObject();
  }
  j.String("seed", std::to_string(c.seed));
  j.BeginObject("penalty");
  j.String("reference", c.penalty_reference);
  j.EndObject();
  j.BeginObject("allocation");
  j.String("method", c.allocation.method);
  j.Number("singular_fraction", c.allocation.singular_fraction);
  j.Number("regularization", c.allocation.regularization);
  j.EndObject();
  j.BeginObject("disturbances");
  j.Bool("gravity_gradient", c.disturbances.gravity_gradient);
  j.Numbers("residual_dipole_Am2",
            std::vector<double>(c.disturbances.residual_dipole_Am2.begin(), c.disturbances.residual_dipole_Am2.end()));
  j.EndObject();
  j.String("truth_model", truth_label);
  j.String("truth_model_file", truth_model_file);
  j.Bool("allow_outside_validity", c.allow_outside_validity);
  j.BeginObject("metrics");
  j.Number("settling_band_deg", ConfiguredDegrees(c.metrics.settling_band_rad));
  j.Number("convergence_tolerance_deg", ConfiguredDegrees(c.metrics.convergence_tolerance_rad));
  j.EndObject();
  WriteFlightModesJson(j, c.flight, bdot_gain_resolved);
  j.EndObject();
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
    out << L.name << ',' << L.status << ',' << (L.converged ? "true" : "false");
    for (double v : Degrees(L.final_attitude_rad)) out << ',' << FormatDouble(v);
    out << ',' << (std::isfinite(L.settling_time_s) ? FormatDouble(L.settling_time_s) : "");
    for (double v : Vec(L.effort_commanded_Nms)) out << ',' << FormatDouble(v);
    for (double v : Vec(L.effort_applied_Nms)) out << ',' << FormatDouble(v);
    out << ',' << FormatDouble(L.dipole_effort_Am2s) << ',' << FormatDouble(L.dipole_energy_A2m4s) << ','
        << FormatDouble(L.wheel_effort_Nms) << ',' << FormatDouble(L.max_dipole_Am2) << ',' << L.rod_saturated_steps
        << ',' << L.wheel_saturated_steps << ',' << L.near_singular_steps << '\n';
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
