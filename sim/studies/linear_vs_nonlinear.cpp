// Study `linear_vs_nonlinear` (paper Figs. 13-14 and Table 4): the reference field along one orbit,
// rotated into the body frame with equal 3-2-1 angles φ = θ = ψ = α by the exact R_BO and by its
// small-angle form, and the error index of paper Eq. 23 per body axis and for the intensity:
//   ε_i = 100 · |B_i^NL − B_i^L| / |B_i^NL|   (i = x, y, z: roll, pitch, yaw axes)
//   ε_F = 100 · | |B^NL| − |B^L| | / |B^NL|
// averaged and maximised over the samples. Computed with the standard R_BO (docs/conventions.md) and
// with the paper's printed Eqs. 21-22, which are the transposes (body → orbital).
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "sim/io/general_format.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {
namespace {

struct Form {
  const char* name;
  Eigen::Matrix3d (*nonlinear)(const EulerAngles321&);
  Eigen::Matrix3d (*linearized)(const EulerAngles321&);
};

constexpr Form kForms[] = {{"standard", R_BO_Nonlinear, R_BO_Linearized},
                           {"paper_printed", R_BO_PaperPrintedNonlinear, R_BO_PaperPrintedLinearized}};

}  // namespace

void RunLinearVsNonlinear(StudyRun& run) {
  YamlReader& r = run.config;
  const StudyFieldConfig field = ReadStudyField(r, "IGRF12", "2016-01-01T00:00:00Z");
  const double altitude_km = ReadBounded(r, "altitude_km", 500.0, 0.0, 40000.0);
  const double inclination_deg = ReadBounded(r, "inclination_deg", 0.0, 0.0, 180.0);
  const double raan_deg = ReadBounded(r, "raan_deg", 0.0, -360.0, 360.0);
  const int samples = ReadBoundedInteger(r, "samples_per_orbit", 600, 2, 10000000);
  const std::vector<double> angles_deg = ReadRange(r, "angle_deg", 0.0, 30.0, 1.0, 0.0, 90.0);
  const std::vector<double> trace_angles_deg = ReadRange(r, "trace_angle_deg", 0.0, 30.0, 10.0, 0.0, 90.0);
  r.RejectUnknownKeys();

  const OrbitTrackSpec spec{altitude_km * 1000.0, inclination_deg * kDegToRad, raan_deg * kDegToRad, 0.0, field.epoch};
  const double period_s = OrbitPeriod_s(spec);
  const OrbitTrack track = SampleOrbitTrack(spec, UniformTimes(period_s / samples, static_cast<std::size_t>(samples)));
  const std::vector<Eigen::Vector3d> B_O = PaperModelAlongTrack_O(PaperModel::kReference, *field.models, track);

  CsvTable& table = run.output.Table(
      "error_index.csv",
      {"angle_deg", "form", "roll_mean_percent", "pitch_mean_percent", "yaw_mean_percent", "total_mean_percent",
       "roll_max_percent", "pitch_max_percent", "yaw_max_percent", "total_max_percent", "total_bound_percent",
       "roll_max_time_s", "roll_max_Bx_NL_nT", "min_abs_Bx_NL_nT"});
  run.results.Integer("samples", static_cast<long long>(track.size()));
  run.results.Number("period_s", period_s);
  run.results.Numbers("angle_deg", angles_deg);
  run.results.BeginObject("forms");
  for (const Form& form : kForms) {
    std::vector<double> avg[4], mx[4], bound;
    for (double a_deg : angles_deg) {
      const double a = a_deg * kDegToRad;
      const EulerAngles321 angles{a, a, a};
      const Eigen::Matrix3d R_NL = form.nonlinear(angles), R_L = form.linearized(angles);
      std::vector<double> e[4];
      double roll_max = -1.0, roll_max_time = 0.0, roll_max_Bx = 0.0, min_abs_Bx = INFINITY;
      for (std::size_t k = 0; k < track.size(); ++k) {
        const Eigen::Vector3d nl = R_NL * B_O[k], l = R_L * B_O[k];
        for (int i = 0; i < 3; ++i) e[i].push_back(100.0 * std::fabs(nl[i] - l[i]) / std::fabs(nl[i]));
        e[3].push_back(100.0 * std::fabs(nl.norm() - l.norm()) / nl.norm());
        if (e[0].back() > roll_max) {  // where the roll index peaks, and the component there
          roll_max = e[0].back();
          roll_max_time = track.time_s[k];
          roll_max_Bx = nl.x();
        }
        min_abs_Bx = std::min(min_abs_Bx, std::fabs(nl.x()));
      }
      // The intensity error has a closed form: R_L = I ± A with A skew, so |R_L b|² = |b|² + |A b|²,
      // and for φ = θ = ψ = α, |A b|² ≤ 3 α² |b|² (equality when b_x + b_y + b_z = 0).
      bound.push_back(100.0 * (std::sqrt(1.0 + 3.0 * a * a) - 1.0));
      std::vector<CsvCell> row = {a_deg, form.name};
      for (int i = 0; i < 4; ++i) {
        const MeanMax s = MeanAndMax(e[i]);
        avg[i].push_back(s.mean);
        mx[i].push_back(s.max);
      }
      for (int i = 0; i < 4; ++i) row.emplace_back(avg[i].back());
      for (int i = 0; i < 4; ++i) row.emplace_back(mx[i].back());
      row.emplace_back(bound.back());
      row.emplace_back(roll_max_time);
      row.emplace_back(roll_max_Bx * kNanoteslaPerTesla);
      row.emplace_back(min_abs_Bx * kNanoteslaPerTesla);
      table.AddRow(row);
    }
    static constexpr const char* kAxes[4] = {"roll", "pitch", "yaw", "total"};
    run.results.BeginObject(form.name);
    for (int i = 0; i < 4; ++i) {
      run.results.Numbers(std::string(kAxes[i]) + "_mean_percent", avg[i]);
      run.results.Numbers(std::string(kAxes[i]) + "_max_percent", mx[i]);
    }
    run.results.Numbers("total_bound_percent", bound);
    run.results.EndObject();
  }
  run.results.EndObject();

  // Fig. 13: the intensity along the orbit with the exact and the linearized rotation.
  std::vector<std::string> columns = {"time_s", "arg_latitude_deg", "total_NL_nT"};
  for (double a : trace_angles_deg) columns.push_back("total_L_" + FormatDouble(a) + "deg_nT");
  for (double a : trace_angles_deg) columns.push_back("Bx_NL_" + FormatDouble(a) + "deg_nT");
  CsvTable& trace = run.output.Table("intensity_trace.csv", columns);
  for (std::size_t k = 0; k < track.size(); ++k) {
    std::vector<CsvCell> row = {track.time_s[k], track.arg_latitude_rad[k] * kRadToDeg, B_O[k].norm() * kNanoteslaPerTesla};
    for (double a_deg : trace_angles_deg) {
      const double a = a_deg * kDegToRad;
      row.emplace_back((R_BO_Linearized({a, a, a}) * B_O[k]).norm() * kNanoteslaPerTesla);
    }
    for (double a_deg : trace_angles_deg) {
      const double a = a_deg * kDegToRad;
      row.emplace_back((R_BO_Nonlinear({a, a, a}) * B_O[k]).x() * kNanoteslaPerTesla);
    }
    trace.AddRow(row);
  }
}

}  // namespace magsim
