#include "run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fieldmodels/constants.hpp"
#include "sim/json_writer.hpp"
#include "sim/version.hpp"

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

std::string LoopCsvHeader() {
  return "time_s,roll_deg,pitch_deg,yaw_deg,w_x_deg_s,w_y_deg_s,w_z_deg_s,"
         "Tc_x_Nm,Tc_y_Nm,Tc_z_Nm,T_x_Nm,T_y_Nm,T_z_Nm,m_x_Am2,m_z_Am2,tau_wheel_Nm,h_wheel_Nms,"
         "Bmodel_x_nT,Bmodel_y_nT,Bmodel_z_nT,Btrue_x_nT,Btrue_y_nT,Btrue_z_nT\n";
}

std::array<double, kLoopCsvColumns> LoopCsvValues(const LoopSample& s) {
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
          s.B_true_B_T.z() * kNanoteslaPerTesla};
}

LoopCsvWriter::LoopCsvWriter(const std::string& path, int digits) : file_(path), digits_(digits) {}

void LoopCsvWriter::StartBuffer() {
  // Allocated on first use, that is on the writer thread of AsyncLoopLogs, which then also takes
  // the page faults of first touching it.
  buffer_.resize(kBufferBytes);
  const std::string header = LoopCsvHeader();
  std::memcpy(buffer_.data(), header.data(), header.size());
  used_ = header.size();
}

void LoopCsvWriter::Write(const LoopSample& s) {
  const std::array<double, kLoopCsvColumns> values = LoopCsvValues(s);
  // Formatted straight into the byte buffer (no std::string appends): the text of the logs is the
  // writer thread's whole job, and appends cost as much as the formatting.
  if (buffer_.empty()) StartBuffer();
  if (used_ + kMaxRowBytes > buffer_.size()) Flush();
  char* end = FormatGeneralRow(buffer_.data() + used_, values, digits_);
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

Penalties ComputePenalties(const RunSummary& s) {
  Penalties p;
  const LoopMetrics* d = FindLoop(s, "dipole");
  const LoopMetrics* r = FindLoop(s, "igrf");
  if (!d || !r) {
    p.note = "no loops named dipole and igrf";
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
void WriteScenarioJson(JsonWriter& j, const ScenarioConfig& c, const std::string& truth_label,
                       const std::string& truth_model_file) {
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
  j.Number("rods_max_dipole_Am2", c.actuators.max_rod_dipole_Am2);
  j.Number("wheel_max_torque_Nm", c.actuators.max_wheel_torque_Nm);
  j.Number("wheel_max_momentum_Nms", c.actuators.max_wheel_momentum_Nms);
  j.String("note", "null means unlimited");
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
  j.EndObject();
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
    j.EndObject();
  }
  j.EndArray();
  const Penalties p = ComputePenalties(s);
  j.BeginObject("penalty_percent");
  j.String("definition", "100 (E_dipole - E_igrf) / E_igrf of the applied effort integrals");
  if (!p.available) j.String("note", p.note);
  j.Number("roll", p.roll);
  j.Number("yaw", p.yaw);
  j.Number("roll_yaw", p.roll_yaw);
  j.Number("dipole_effort", p.dipole_effort);
  j.Number("dipole_energy", p.dipole_energy);
  j.EndObject();
  WriteScenarioJson(j, c, s.truth_label, s.truth_model_file);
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
  WriteScenarioJson(j, c, check.truth_label, check.truth_model_file);
  j.EndObject();
  j.End();
}

}  // namespace magsim
