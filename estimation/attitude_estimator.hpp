#pragma once
/// The attitude-estimation stage of a loop: from the sensor readings (and, for the truth-based
/// estimator, the truth) to the attitude estimate the flight software flies with — the 3-2-1 angles
/// of B relative to O, R_BI and the body rate relative to O (Measurement's estimate members). The
/// estimators come from the registry (estimator_registry.cpp), one line per estimator, chosen once
/// at set-up; an estimator whose configuration asks for no error is not built, and the loop then
/// knows the true attitude (IdealAttitude below).
#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include <Eigen/Geometry>

#include "sensors/measurement.hpp"
#include "sensors/sensors_config.hpp"

namespace magsim {

class AttitudeEstimator {
 public:
  virtual ~AttitudeEstimator() = default;
  /// One control sample, after the sensors: writes the estimate members of `m`. Never throws.
  virtual void Estimate(const TruthSample& truth, Measurement& m) = 0;
  /// The covariance of the attitude error δθ in B of the last estimate (vector_observation.hpp's
  /// convention), when the estimator has one; the outputs' 3σ bounds and NEES come from it.
  virtual bool Covariance(Eigen::Matrix3d& /*P_B_rad2*/) const { return false; }
};

/// What an estimator is built from. The references are the loop's OWN knowledge of the world: the
/// field of its on-board model in I (the truth's field for a loop without a model: the ideal loop and
/// `field: magnetometer` loops) and the Sun's direction from the satellite in I (the ephemeris of
/// environment/sun.hpp), both updated by the environment at every control sample.
struct EstimatorContext {
  const SensorsConfig& config;
  std::uint64_t run_seed;
  double control_period_s;                 ///< [s]
  const Eigen::Vector3d* B_reference_I_T;  ///< the loop's field model in I [T]
  bool reference_is_truth;                 ///< the reference model is the truth model (no model error)
  const Eigen::Vector3d* sun_I;            ///< unit vector satellite → Sun in I; null without the Sun [-]
  Eigen::Quaterniond q_IB_a_priori;        ///< the attitude the flight software is given at t = 0 (body → I)
};

/// The estimate members of `m` from an estimate of q_IB and of the body rate (the on-board orbit:
/// R_OI and w_OI_O of the sample, as IdealAttitude).
void WriteAttitudeEstimate(const TruthSample& truth, const Eigen::Quaterniond& q_IB, const Eigen::Vector3d& w_BI_B_rad_s,
                           Measurement& m);

/// The estimate of a loop that knows its attitude exactly: the truth, bit for bit; the rate relative
/// to O from the rate reading and the on-board orbit (w_OI_O).
inline void IdealAttitude(const TruthSample& truth, Measurement& m) {
  m.attitude_est_rad = truth.attitude_rad;
  m.R_BI_est = truth.R_BI;
  m.w_BO_B_rad_s = m.w_BI_B_rad_s - truth.R_BO * truth.w_OI_O_rad_s;
}

struct EstimatorEntry {
  std::string_view name;
  std::string_view doc;
  /// The stage, or null when it is not the configured estimator or the loop knows its attitude
  /// exactly. `context.run_seed` seeds its noise.
  std::unique_ptr<AttitudeEstimator> (*make)(const EstimatorContext& context);
};

extern const std::array<EstimatorEntry, 4> kEstimators;

}  // namespace magsim
