#include "loop_environment.hpp"

#include <algorithm>
#include <span>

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
    MAGSIM_CHECK(ahead_states_.empty(), "on-board models are all known before the first step");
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

void LoopEnvironment::FillAhead(long long first) {
  if (ahead_error_ && first == ahead_error_step_) std::rethrow_exception(ahead_error_);
  // Steps 0 … StepCount() inclusive; a caller outside them (tests) gets a block of one step.
  const long long end = std::max(first + 1, std::min(first + kLookAheadSteps, config_.StepCount() + 1));
  const long long control_ratio = config_.StepsPerControlSample();
  ahead_first_ = first;
  ahead_states_.clear();
  ahead_samples_.clear();
  ahead_control_index_.clear();
  ahead_control_samples_.clear();
  for (long long k = first; k < end; ++k) {
    const double t = static_cast<double>(k) * config_.step_s;  // integer tick → time, no accumulated sum
    OrbitState s;
    try {
      s = orbit_->At(t);
    } catch (...) {
      if (k == first) throw;
      ahead_error_ = std::current_exception();  // thrown when the run gets to step k
      ahead_error_step_ = k;
      break;
    }
    OrbitSample sample;
    sample.r_I_m = s.r_I_m;
    sample.R_OI = R_OI(s.r_I_m, s.v_I_m_s);
    sample.R_IE = R_IE(GreenwichMeanSiderealAngle(config_.epoch.PlusSeconds(t)));
    sample.r_E_m = sample.R_IE.transpose() * s.r_I_m;
    sample.arg_latitude_rad = s.arg_latitude_rad;
    const bool control = k % control_ratio == 0;
    ahead_control_index_.push_back(control ? static_cast<long long>(ahead_control_samples_.size()) : -1);
    if (control) ahead_control_samples_.push_back(sample);
    ahead_states_.push_back(s);
    ahead_samples_.push_back(sample);
  }
  ahead_truth_I_.resize(ahead_samples_.size());
  truth_.Field_I_T(ahead_samples_, ahead_truth_I_, r_E_scratch_);
  const std::size_t controls = ahead_control_samples_.size();
  ahead_models_I_.resize(models_.size() * controls);
  for (std::size_t j = 0; j < models_.size(); ++j) {
    models_[j]->Field_I_T(ahead_control_samples_, std::span(ahead_models_I_).subspan(j * controls, controls),
                          r_E_scratch_);
  }
}

void LoopEnvironment::Update(long long k, bool control_sample) {
  const long long ahead_end = ahead_first_ + static_cast<long long>(ahead_states_.size());
  if (k < ahead_first_ || k >= ahead_end) FillAhead(k);
  const std::size_t i = static_cast<std::size_t>(k - ahead_first_);
  time_s_ = static_cast<double>(k) * config_.step_s;
  const OrbitState& s = ahead_states_[i];
  sample_ = ahead_samples_[i];
  v_I_m_s_ = s.v_I_m_s;
  B_true_I_ = ahead_truth_I_[i];
  if (sun_enabled_) {
    sun_ = sun_track_.At(time_s_);  // the ephemeris at knots every 600 s, interpolated (environment/sun_track.hpp)
    illuminated_fraction_ = IlluminatedFraction(config_.environment.shadow, sample_.r_I_m, sun_.r_Sun_I_m);
    const Eigen::Vector3d to_sun_I_m = sun_.r_Sun_I_m - sample_.r_I_m;
    sun_distance_m_ = to_sun_I_m.norm();
    sun_direction_I_ = to_sun_I_m / sun_distance_m_;  // normalized(), with the norm kept
  }
  if (control_sample) {
    w_OI_O_ = orbit_->AngularVelocity_OI_O(s);
    const long long c = ahead_control_index_[i];
    const std::size_t controls = ahead_control_samples_.size();
    for (std::size_t j = 0; j < models_.size(); ++j) {
      // A control sample off the control period (only tests ask for one) is evaluated on the spot.
      model_field_I_[j] = c >= 0 ? ahead_models_I_[j * controls + static_cast<std::size_t>(c)]
                                 : models_[j]->Field_I_T(sample_);
    }
  }
}

}  // namespace magsim
