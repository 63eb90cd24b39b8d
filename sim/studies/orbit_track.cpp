#include "orbit_track.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/elementary_rotations.hpp"
#include "orbits/orbit.hpp"
#include "core/constants.hpp"
#include "fieldmodels/frames.hpp"
#include "core/input_error.hpp"
#include "fieldmodels/simplified_dipole.hpp"

namespace magsim {

namespace {

double OrbitRadius_m(const OrbitTrackSpec& spec) {
  if (!(spec.altitude_m >= 0.0) || !std::isfinite(spec.altitude_m)) {
    throw InputError("orbit track: altitude = " + std::to_string(spec.altitude_m) + " m: must be ≥ 0 and finite");
  }
  return kOrbitReferenceRadius_m + spec.altitude_m;
}

double MeanMotion_rad_s(double radius_m) { return std::sqrt(kEarthMu_m3_s2 / (radius_m * radius_m * radius_m)); }

}  // namespace

double OrbitPeriod_s(const OrbitTrackSpec& spec) { return 2.0 * kPi / MeanMotion_rad_s(OrbitRadius_m(spec)); }

OrbitTrack SampleOrbitTrack(const OrbitTrackSpec& spec, std::span<const double> times_s) {
  OrbitTrack t;
  t.spec = spec;
  t.radius_m = OrbitRadius_m(spec);
  t.mean_motion_rad_s = MeanMotion_rad_s(t.radius_m);
  const Eigen::Matrix3d R_IP = R3(-spec.raan_rad) * R1(-spec.inclination_rad);  // orbit plane → I
  const std::size_t n = times_s.size();
  t.time_s.assign(times_s.begin(), times_s.end());
  t.arg_latitude_rad.resize(n);
  t.r_E_m.resize(n);
  t.R_OE.resize(n);
  t.R_IE.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double u = spec.arg_latitude_rad + t.mean_motion_rad_s * times_s[k];
    const Eigen::Vector3d r_I = R_IP * Eigen::Vector3d(std::cos(u), std::sin(u), 0.0) * t.radius_m;
    const Eigen::Vector3d v_dir_I = R_IP * Eigen::Vector3d(-std::sin(u), std::cos(u), 0.0);
    const Eigen::Matrix3d R_IE_k = R_IE(GreenwichMeanSiderealAngle(spec.epoch.PlusSeconds(times_s[k])));
    t.arg_latitude_rad[k] = u;
    t.R_IE[k] = R_IE_k;
    t.r_E_m[k] = R_IE_k.transpose() * r_I;
    t.R_OE[k] = R_OI(r_I, v_dir_I) * R_IE_k;
  }
  return t;
}

std::vector<double> UniformTimes(double step_s, std::size_t count) {
  std::vector<double> t(count);
  for (std::size_t k = 0; k < count; ++k) t[k] = static_cast<double>(k) * step_s;  // integer ticks, no sums
  return t;
}

std::size_t StepsToCover(double duration_s, double step_s) {
  return static_cast<std::size_t>(std::ceil(duration_s / step_s));
}

std::string PaperModelName(PaperModel model) {
  switch (model) {
    case PaperModel::kSimplifiedDipole: return "simplified_dipole";
    case PaperModel::kCenteredDipole: return "centered_dipole";
    case PaperModel::kDipole: return "dipole";
    case PaperModel::kQuadrupole: return "quadrupole";
    case PaperModel::kOctupole: return "octupole";
    case PaperModel::kSedecimupole: return "sedecimupole";
    case PaperModel::kReference: return "reference";
  }
  return "?";
}

ModelSet::ModelSet(std::shared_ptr<const CoefficientModel> model, double decimal_year)
    : model_(std::move(model)), decimal_year_(decimal_year) {
  Truncation(FieldKind::kReference);  // rejects an epoch outside the validity window now
}

const GeomagneticField& ModelSet::Truncation(FieldKind kind, int degree) const {
  const int wanted = TruncationDegree(kind, degree, model_->max_degree());
  for (const auto& f : cache_) {
    if (f->kind() == kind && f->degree() == wanted) return *f;
  }
  auto f = std::make_unique<GeomagneticField>(model_, kind, degree);
  f->SetDecimalYear(decimal_year_);
  cache_.push_back(std::move(f));
  return *cache_.back();
}

std::vector<Eigen::Vector3d> FieldAlongTrack_E(const GeomagneticField& field, const OrbitTrack& track) {
  std::vector<Eigen::Vector3d> B_E(track.size());
  field.FieldEcefBatch(track.r_E_m, B_E);
  return B_E;
}

namespace {
FieldKind KindOf(PaperModel model) {
  switch (model) {
    case PaperModel::kCenteredDipole: return FieldKind::kCenteredDipole;
    case PaperModel::kDipole: return FieldKind::kDipole;
    case PaperModel::kQuadrupole: return FieldKind::kQuadrupole;
    case PaperModel::kOctupole: return FieldKind::kOctupole;
    case PaperModel::kSedecimupole: return FieldKind::kSedecimupole;
    default: return FieldKind::kReference;
  }
}
}  // namespace

std::vector<Eigen::Vector3d> PaperModelAlongTrack_O(PaperModel model, const ModelSet& models, const OrbitTrack& track) {
  std::vector<Eigen::Vector3d> B_O(track.size());
  if (model == PaperModel::kSimplifiedDipole) {
    for (std::size_t k = 0; k < track.size(); ++k) {
      B_O[k] = SimplifiedDipoleField_O(track.radius_m, track.spec.inclination_rad, track.arg_latitude_rad[k]);
    }
    return B_O;
  }
  const std::vector<Eigen::Vector3d> B_E = FieldAlongTrack_E(models.Truncation(KindOf(model)), track);
  for (std::size_t k = 0; k < track.size(); ++k) B_O[k] = track.R_OE[k] * B_E[k];
  return B_O;
}

std::vector<double> RelativeIntensityErrorPercent(std::span<const Eigen::Vector3d> B,
                                                  std::span<const Eigen::Vector3d> B_ref) {
  std::vector<double> e(B.size());
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double ref = B_ref[k].norm();
    e[k] = 100.0 * std::fabs(B[k].norm() - ref) / ref;
  }
  return e;
}

MeanMax MeanAndMax(std::span<const double> values) {
  MeanMax r;
  if (values.empty()) return r;
  double sum = 0.0;
  r.max = values[0];
  for (double v : values) {
    sum += v;
    r.max = std::max(r.max, v);
  }
  r.mean = sum / static_cast<double>(values.size());
  return r;
}

}  // namespace magsim
