#pragma once
/// The on-board attitude estimators that determine the attitude from vector readings (keys
/// sensors.attitude.estimator: triad | quest | mekf). Observations at a control sample:
///   magnetometer  b = the reading (normalised), r = the loop's on-board model field in I,
///                 σ = magnetometer_sigma_deg (⊕ model_error_deg when the model is not the truth);
///   sun sensor    b = the reading when valid and new, r = the ephemeris Sun direction in I,
///                 σ = sun_sensor_sigma_deg.
/// A model that is not the truth puts its direction error into every magnetometer observation: that
/// is the cost of a simpler on-board model that determination pays (and the reason these exist).
///
///  * TriadEstimator / QuestEstimator (estimation/triad.hpp, quest.hpp): a solution at every sample
///    with both vectors (TRIAD follows the one with the smaller σ); without two vectors (eclipse, the
///    Sun outside the FOV, no sun sensor) the last estimate is propagated with the rate reading,
///    q ← q ⊗ exp(ω̃ Δt / 2) (dead reckoning, no covariance then). Until the first solution the
///    estimate is the a-priori attitude propagated the same way. The rate is the rate reading.
///  * MekfEstimator (estimation/mekf.hpp): gyro-driven. At its first sample it initialises from
///    TRIAD when both vectors are there, else from the a-priori attitude with
///    initial_attitude_sigma_deg per axis (no correlation) and the bias 0 with
///    initial_bias_sigma_deg_h; then at every sample: propagate over the control period with the rate
///    reading (the mean over the last period for a gyro), update with the magnetometer and, when
///    new and valid, the sun sensor. The rate the flight software reads becomes ω̃ − β̂. A filter
///    that drops (non-finite state) initialises again the same way.
/// Never throw after construction; no allocation per sample.
#include <memory>

#include "estimation/attitude_estimator.hpp"
#include "estimation/mekf.hpp"
#include "estimation/vector_observation.hpp"

namespace magsim {

/// The observations of one control sample (at most two).
class ObservationSet {
 public:
  explicit ObservationSet(const EstimatorContext& context);
  /// Fills the observations from `m`; returns how many there are.
  int Collect(const Measurement& m);
  const VectorObservation& magnetometer() const { return items_[0]; }
  bool has_magnetometer() const { return has_magnetometer_; }
  bool has_sun() const { return has_sun_; }
  /// The two observations, the more accurate first (precondition: Collect returned 2).
  const VectorObservation& first() const { return sun_first_ ? items_[1] : items_[0]; }
  const VectorObservation& second() const { return sun_first_ ? items_[0] : items_[1]; }
  const VectorObservation* data() const { return items_; }
  const VectorObservation& sun() const { return items_[1]; }

 private:
  const Eigen::Vector3d* B_reference_I_;
  const Eigen::Vector3d* sun_I_;
  double sigma_magnetometer_;
  double model_sigma_;       ///< the model's direction error, in quadrature (0 for an exact model) [rad]
  double noise_T_;           ///< from_noise: the magnetometer's σ per axis [T]; 0 otherwise
  double sigma_sun_;
  bool sun_first_;
  bool has_magnetometer_{false};
  bool has_sun_{false};
  VectorObservation items_[2];
};

/// TRIAD or QUEST at every sample with two vectors, dead reckoning otherwise.
class SnapshotEstimator final : public AttitudeEstimator {
 public:
  enum class Method { kTriad, kQuest };
  SnapshotEstimator(const EstimatorContext& context, Method method);
  void Estimate(const TruthSample& truth, Measurement& m) override;
  bool Covariance(Eigen::Matrix3d& P_B_rad2) const override;

 private:
  ObservationSet observations_;
  Method method_;
  double dt_s_;
  Eigen::Quaterniond q_IB_;
  Eigen::Matrix3d P_B_rad2_{Eigen::Matrix3d::Zero()};
  bool covariance_valid_{false};
  bool started_{false};
};

class MekfEstimator final : public AttitudeEstimator {
 public:
  explicit MekfEstimator(const EstimatorContext& context);
  void Estimate(const TruthSample& truth, Measurement& m) override;
  bool Covariance(Eigen::Matrix3d& P_B_rad2) const override;

 private:
  void Initialise();

  ObservationSet observations_;
  Mekf filter_;
  double dt_s_;
  Eigen::Quaterniond q_IB_a_priori_;
  double initial_attitude_sigma_rad_;
  double initial_bias_sigma_rad_s_;
};

/// The MEKF's configuration for `context` (its gyro model, initial bias σ, model-error σ).
MekfConfig MekfConfigOf(const EstimatorContext& context);

}  // namespace magsim
