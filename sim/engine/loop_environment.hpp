#pragma once
/// The environment stage of the closed loop (docs/architecture.md "environment"): what every loop shares
/// at a step, computed once per step: the orbit, the Earth rotation (GMST only), the TRUE field in I,
/// and at control samples the field of every distinct on-board model in I. A loop whose model is the
/// truth reuses the truth sample. Built in place and never moved or copied: loops hold pointers to
/// the per-step fields.
///
/// The orbit is a function of time alone, so Update computes it a block of steps ahead (kLookAheadSteps):
/// the orbit samples of the block in order, then the truth field of the whole block, and the on-board
/// models' fields at its control samples, through the batch field evaluator (bit for bit the values of
/// one call per step, at 0.57 of its cost per point with the AVX2 kernel, docs/performance.md). Memory stays a block, whatever the duration. An error of the
/// orbit (SGP4: decay) found ahead is thrown at the step it belongs to, as without the look-ahead.
#include <exception>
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
  /// The look-ahead holds the models' fields at k % StepsPerControlSample() == 0; a control sample
  /// elsewhere (only tests ask for one) evaluates them on the spot. Fastest for k = 0, 1, 2, …
  void Update(long long k, bool control_sample);

  /// Steps computed ahead in one block (a few tens of kB; the batch evaluator's 16 lanes many times).
  static constexpr long long kLookAheadSteps = 256;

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
  OrbitState orbit_state_{};

  // The look-ahead block: steps ahead_first_ … ahead_first_ + ahead_states_.size() − 1.
  void FillAhead(long long first);
  long long ahead_first_{0};
  std::vector<OrbitState> ahead_states_;
  std::vector<OrbitSample> ahead_samples_;
  std::vector<Eigen::Vector3d> ahead_truth_I_;
  std::vector<long long> ahead_control_index_;       ///< per step: its index among the control samples, or −1
  std::vector<OrbitSample> ahead_control_samples_;  ///< the block's control samples, in order
  std::vector<Eigen::Vector3d> ahead_models_I_;     ///< per model j: one field per control sample
  std::vector<Eigen::Vector3d> r_E_scratch_;
  std::exception_ptr ahead_error_;                  ///< the orbit's error at step ahead_error_step_
  long long ahead_error_step_{-1};
  double time_s_{0.0};
  bool sun_enabled_{false};
  InterpolatedSun sun_track_;
  SunPosition sun_{Eigen::Vector3d::Zero(), 0.0};
  Eigen::Vector3d sun_direction_I_{Eigen::Vector3d::Zero()};
  double sun_distance_m_{0.0};
  double illuminated_fraction_{1.0};
};

}  // namespace magsim
