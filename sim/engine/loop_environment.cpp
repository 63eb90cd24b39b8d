#include "loop_environment.hpp"


#include "fieldmodels/frames.hpp"
#include "core/time.hpp"
#include "core/check.hpp"
#include "core/constants.hpp"
#include "environment/shadow.hpp"

namespace magsim {

FieldRunContext FieldRunContextOf(const ScenarioConfig& c) {
  return {c.field.data_dir, c.field.allow_outside_validity, c.epoch, c.duration_s,
          kOrbitReferenceRadius_m + c.orbit.circular.altitude_m, c.orbit.circular.inclination_rad, c.source_file};
}

LoopEnvironment::LoopEnvironment(const ScenarioConfig& c)
    : config_(c),
      orbit_(MakeOrbitPropagator(c.orbit, c.epoch)),
      truth_(c.field.truth, FieldRunContextOf(c)),
      sun_track_(c.epoch) {
  models_.reserve(c.loops.size());
  model_field_I_.reserve(c.loops.size());
}

const Eigen::Vector3d* LoopEnvironment::ModelField_I(const FieldSpec& spec, std::string_view model_key) {
  if (spec == config_.field.truth) return &B_true_I_;
  std::size_t j = 0;
  while (j < models_.size() && !(models_[j]->spec() == spec)) ++j;
  if (j == models_.size()) {
    MAGSIM_CHECK(models_.size() < models_.capacity(), "more on-board models than loops");
    models_.push_back(std::make_unique<FieldSource>(spec, FieldRunContextOf(config_), model_key));
    model_field_I_.emplace_back(Eigen::Vector3d::Zero());
  }
  return &model_field_I_[j];
}

const FieldSource& LoopEnvironment::SourceOf(const Eigen::Vector3d* field) const {
  for (std::size_t j = 0; j < models_.size(); ++j) {
    if (field == &model_field_I_[j]) return *models_[j];
  }
  return truth_;
}

void LoopEnvironment::Update(long long k, bool control_sample) {
  const double t = static_cast<double>(k) * config_.step_s;  // integer tick → time, no accumulated sum
  time_s_ = t;
  const OrbitState s = orbit_->At(t);
  sample_.r_I_m = s.r_I_m;
  v_I_m_s_ = s.v_I_m_s;
  sample_.R_OI = R_OI(s.r_I_m, s.v_I_m_s);
  sample_.R_IE = R_IE(GreenwichMeanSiderealAngle(config_.epoch.PlusSeconds(t)));
  sample_.r_E_m = sample_.R_IE.transpose() * s.r_I_m;
  sample_.arg_latitude_rad = s.arg_latitude_rad;
  B_true_I_ = truth_.Field_I_T(sample_);
  if (sun_enabled_) {
    sun_ = sun_track_.At(t);  // the ephemeris at knots every 600 s, interpolated (environment/sun_track.hpp)
    illuminated_fraction_ = IlluminatedFraction(config_.environment.shadow, sample_.r_I_m, sun_.r_Sun_I_m);
    const Eigen::Vector3d to_sun_I_m = sun_.r_Sun_I_m - sample_.r_I_m;
    sun_distance_m_ = to_sun_I_m.norm();
    sun_direction_I_ = to_sun_I_m / sun_distance_m_;  // normalized(), with the norm kept
  }
  if (control_sample) {
    w_OI_O_ = orbit_->AngularVelocity_OI_O(s);
    for (std::size_t j = 0; j < models_.size(); ++j) model_field_I_[j] = models_[j]->Field_I_T(sample_);
  }
}

}  // namespace magsim
