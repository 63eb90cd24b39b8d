#include "track_fields.hpp"

#include <algorithm>
#include <cmath>

#include "fieldmodels/simplified_dipole.hpp"

namespace magsim {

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
