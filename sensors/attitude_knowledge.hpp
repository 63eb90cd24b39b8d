#pragma once
/// Attitude knowledge of the flight software (docs/conventions.md "Sensors, laws and orbits"):
///   estimated 3-2-1 angles = true angles of B relative to O + white Gaussian noise per angle (1σ),
///   R_BI_est = R_BO(estimated angles) · R_OI.
/// The controller and every model-based allocation use the estimate; the plant and the metrics use
/// the truth. With noise 0 the estimate IS the truth (the same matrix, bit for bit, no draws).
/// Never throws; finite inputs give finite outputs.
#include <Eigen/Core>

#include "core/random_stream.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

struct AttitudeKnowledgeConfig {   // section `sensors.attitude`
  double noise_rad{0.0};           ///< 1σ per Euler angle [rad]

  template <class V>
  void Describe(V& v) {
    v(schema::Number("noise_deg", noise_rad).Unit(units::kDegrees).In(schema::Range::Closed(0, 10))
          .Doc("white Gaussian noise per estimated Euler angle"));
  }
};

struct AttitudeEstimate {
  Eigen::Vector3d angles_rad;      ///< estimated roll, pitch, yaw of B relative to O [rad]
  Eigen::Matrix3d R_BI;            ///< inertial → body with the estimated angles [-]
};

class AttitudeKnowledge {
 public:
  explicit AttitudeKnowledge(const AttitudeKnowledgeConfig& config) : noise_rad_(config.noise_rad) {}
  /// true_angles_rad: roll, pitch, yaw of B relative to O; R_OI: inertial → orbital; R_BI_true: the
  /// true inertial → body rotation (returned as is when the noise is 0). Draws three deviates when
  /// the noise is > 0.
  AttitudeEstimate Estimate(const Eigen::Vector3d& true_angles_rad, const Eigen::Matrix3d& R_OI,
                            const Eigen::Matrix3d& R_BI_true, RandomStream& noise) const;

 private:
  double noise_rad_;
};

}  // namespace magsim
