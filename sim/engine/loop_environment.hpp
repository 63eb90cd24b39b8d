#pragma once
/// The environment stage of the closed loop (docs/architecture.md "environment"): what every loop shares
/// at a step, computed once per step: the orbit, the Earth rotation (GMST only), the TRUE field in I,
/// and at control samples the field of every distinct on-board model in I. A loop whose model is the
/// truth reuses the truth sample. Built in place and never moved or copied: loops hold pointers to
/// the per-step fields.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "orbits/orbit_propagator.hpp"
#include "environment/field_source.hpp"
#include "environment/sun.hpp"
#include "environment/sun_track.hpp"
#include "sim/config/scenario_config.hpp"

namespace magsim {

/// The field sources' view of the run (data directory, validity policy, run window, the simplified
/// dipole's reference circle).
FieldRunContext FieldRunContextOf(const ScenarioConfig& config);

class LoopEnvironment {
 public:
  /// Throws InputError for an unusable orbit (orbit_source.hpp), a missing model file or a run outside
  /// the truth's validity.
  explicit LoopEnvironment(const ScenarioConfig& config);
  LoopEnvironment(const LoopEnvironment&) = delete;
  LoopEnvironment& operator=(const LoopEnvironment&) = delete;

  /// The per-step field in I of on-board model `spec`, built once per distinct spec (InputError as
  /// the constructor). The pointer stays valid for the environment's life.
  /// `model_key` names the key of the first loop that flies the model (for the validity message).
  const Eigen::Vector3d* ModelField_I(const FieldSpec& spec, std::string_view model_key);
  /// The FieldSource behind a pointer returned by ModelField_I.
  const FieldSource& SourceOf(const Eigen::Vector3d* field) const;

  /// From now on every Update also computes the Sun and the illuminated fraction (section
  /// `environment`); called by the loop builder when a configured stage reads them.
  void EnableSun() { sun_enabled_ = true; }
  bool sun_enabled() const { return sun_enabled_; }
  /// The Sun seen from the Earth's centre in I at the current step (valid when sun_enabled()): the
  /// ephemeris interpolated between knots 600 s apart (environment/sun_track.hpp; within 1e-12 rad
  /// and 3.2e-11 relative of LowPrecisionSunPosition), the same for every stage that reads it.
  const SunPosition& sun() const { return sun_; }
  /// The unit vector from the satellite to the Sun in I at the current step (zero when the Sun is off).
  const Eigen::Vector3d& sun_direction_I() const { return sun_direction_I_; }
  /// The satellite–Sun distance at the current step [m] (0 when the Sun is off).
  double sun_distance_m() const { return sun_distance_m_; }
  /// The satellite's illuminated fraction ν ∈ [0, 1] at the current step (1 when the Sun is off).
  double illuminated_fraction() const { return illuminated_fraction_; }

  /// Advances to step k (t = k·step): orbit sample and truth always, models when control_sample.
  void Update(long long k, bool control_sample);

  OrbitPropagator& orbit() { return *orbit_; }
  const FieldSource& truth() const { return truth_; }
  const OrbitSample& sample() const { return sample_; }
  /// The satellite's velocity in I at the current step [m/s] (the aerodynamic stage's flow).
  const Eigen::Vector3d& v_I_m_s() const { return v_I_m_s_; }
  const Eigen::Vector3d& B_true_I_T() const { return B_true_I_; }
  /// The orbital frame's rate w_OI_O at the last control sample [rad/s] (the on-board orbit knowledge
  /// the estimators use for the rate relative to O).
  const Eigen::Vector3d& w_OI_O_rad_s() const { return w_OI_O_; }
  double time_s() const { return time_s_; }

 private:
  const ScenarioConfig& config_;
  std::unique_ptr<OrbitPropagator> orbit_;  ///< chosen once from orbit.type
  FieldSource truth_;
  Eigen::Vector3d B_true_I_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d w_OI_O_{Eigen::Vector3d::Zero()};
  // Reserved for one model per loop, so the pointers handed out stay valid.
  std::vector<std::unique_ptr<FieldSource>> models_;
  std::vector<Eigen::Vector3d> model_field_I_;
  OrbitSample sample_;
  Eigen::Vector3d v_I_m_s_{Eigen::Vector3d::Zero()};
  double time_s_{0.0};
  bool sun_enabled_{false};
  InterpolatedSun sun_track_;
  SunPosition sun_{Eigen::Vector3d::Zero(), 0.0};
  Eigen::Vector3d sun_direction_I_{Eigen::Vector3d::Zero()};
  double sun_distance_m_{0.0};
  double illuminated_fraction_{1.0};
};

}  // namespace magsim
