#include "field_source.hpp"

#include "core/check.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "fieldmodels/simplified_dipole.hpp"
#include "core/time.hpp"

namespace magsim {

FieldKind HarmonicKind(FieldModelKind kind) {
  switch (kind) {
    case FieldModelKind::kReference: return FieldKind::kReference;
    case FieldModelKind::kCenteredDipole: return FieldKind::kCenteredDipole;
    case FieldModelKind::kDipole: return FieldKind::kDipole;
    case FieldModelKind::kQuadrupole: return FieldKind::kQuadrupole;
    case FieldModelKind::kOctupole: return FieldKind::kOctupole;
    case FieldModelKind::kSedecimupole: return FieldKind::kSedecimupole;
    case FieldModelKind::kDegree: return FieldKind::kDegree;
    case FieldModelKind::kSimplifiedDipole: break;
  }
  MAGSIM_CHECK(false, "the simplified dipole has no spherical-harmonic truncation");
}

FieldSource::FieldSource(const FieldSpec& spec, const FieldRunContext& config, std::string_view model_key)
    : spec_(spec) {
  if (spec.kind == FieldModelKind::kSimplifiedDipole) {
    orbit_radius_m_ = config.circle_radius_m;
    inclination_rad_ = config.circle_inclination_rad;
    return;
  }
  const ValidityPolicy policy =
      config.allow_outside_validity ? ValidityPolicy::kWarnAndExtrapolate : ValidityPolicy::kReject;
  harmonic_.emplace(LoadModel(spec.model, config.data_dir), HarmonicKind(spec.kind), spec.degree, policy);
  // The coefficients are held at the epoch, but the whole run, first step to last, must lie in the
  // model's validity window (docs/conventions.md "Time"): check both ends, naming the keys.
  const UtcTime end = config.epoch.PlusSeconds(config.duration_s);
  try {
    harmonic_->SetDecimalYear(DecimalYear(config.epoch));
    harmonic_->model().CheckValidity(DecimalYear(end), policy);
  } catch (const InputError& e) {
    const bool start_outside = !harmonic_->model().IsValidAt(DecimalYear(config.epoch));
    const std::string when = start_outside ? "epoch = " + FormatUtcIso8601(config.epoch)
                                           : "epoch + duration_s = " + FormatUtcIso8601(end) + " (the run's end)";
    throw InputError(ClipForMessage(config.config_file) + ": " + when + ": " + e.what() + " (" +
                     std::string(model_key) + " = " + ClipForMessage(spec.model) +
                     ": name a model valid then, e.g. " + std::string(kDefaultFieldModel) +
                     " for 2025–2030, or set field.allow_outside_validity: true to extrapolate)");
  }
}

Eigen::Vector3d FieldSource::Field_I_T(const OrbitSample& s) const {
  if (harmonic_) return s.R_IE * harmonic_->FieldEcef(s.r_E_m);
  // Eq. 15 lives in O: rotate back to I.
  return s.R_OI.transpose() * SimplifiedDipoleField_O(orbit_radius_m_, inclination_rad_, s.arg_latitude_rad);
}

void FieldSource::Field_I_T(std::span<const OrbitSample> samples, std::span<Eigen::Vector3d> B_I_T,
                            std::vector<Eigen::Vector3d>& r_E_scratch) const {
  MAGSIM_CHECK(samples.size() == B_I_T.size(), "one field per sample");
  if (!harmonic_) {
    for (std::size_t i = 0; i < samples.size(); ++i) B_I_T[i] = Field_I_T(samples[i]);
    return;
  }
  r_E_scratch.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) r_E_scratch[i] = samples[i].r_E_m;
  // B_E first (into the output), then each rotated to I in place, as the single-sample path does.
  harmonic_->evaluator().FieldEcefBatch(r_E_scratch, B_I_T);
  for (std::size_t i = 0; i < samples.size(); ++i) B_I_T[i] = samples[i].R_IE * Eigen::Vector3d(B_I_T[i]);
}

std::string FieldSource::file() const { return harmonic_ ? harmonic_->model().source_path() : ""; }

Eigen::Vector3d FieldSource::DegreeOneAtEpoch_nT() const {
  if (!harmonic_) return Eigen::Vector3d::Zero();
  // The constructor checked the epoch against the validity window; extrapolating is what the run does.
  const GaussCoefficients g = harmonic_->model().At(harmonic_->decimal_year(), ValidityPolicy::kWarnAndExtrapolate);
  return {g.g(1, 0), g.g(1, 1), g.h(1, 1)};
}

std::string FieldSource::Label() const {
  return harmonic_ ? harmonic_->Label() : std::string("simplified dipole (paper Eq. 15)");
}

}  // namespace magsim
