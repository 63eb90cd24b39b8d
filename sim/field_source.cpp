#include "field_source.hpp"

#include "fieldmodels/constants.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "fieldmodels/simplified_dipole.hpp"

namespace magsim {

FieldSource::FieldSource(const FieldSpec& spec, const ScenarioConfig& config) : spec_(spec) {
  if (spec.kind == "simplified_dipole") {
    orbit_radius_m_ = kOrbitReferenceRadius_m + config.orbit.altitude_m;
    inclination_rad_ = config.orbit.inclination_rad;
    return;
  }
  const FieldKind kind = ParseFieldKind(spec.kind, "kind");
  harmonic_.emplace(LoadModel(spec.model, config.data_dir), kind, spec.degree,
                    config.allow_outside_validity ? ValidityPolicy::kWarnAndExtrapolate : ValidityPolicy::kReject);
  harmonic_->SetDecimalYear(DecimalYear(config.epoch));
}

Eigen::Vector3d FieldSource::Field_I_T(const OrbitSample& s) const {
  if (harmonic_) return s.R_IE * harmonic_->FieldEcef(s.r_E_m);
  // Eq. 15 lives in O: rotate back to I.
  return s.R_OI.transpose() * SimplifiedDipoleField_O(orbit_radius_m_, inclination_rad_, s.arg_latitude_rad);
}

std::string FieldSource::file() const { return harmonic_ ? harmonic_->model().source_path() : ""; }

std::string FieldSource::Label() const {
  return harmonic_ ? harmonic_->Label() : std::string("simplified dipole (paper Eq. 15)");
}

}  // namespace magsim
