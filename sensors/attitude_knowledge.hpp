#pragma once
/// Attitude knowledge of the flight software (docs/conventions.md "Sensors, laws and orbits"):
///   estimated 3-2-1 angles = true angles of B relative to O + white Gaussian noise per angle (1σ),
///   R_BI_est = R_BO(estimated angles) · R_OI.
/// The controller and every model-based allocation use the estimate; the plant and the metrics use
/// the truth. With noise 0 the estimate IS the truth (the same matrix, bit for bit, no draws).
/// Never throws; finite inputs give finite outputs.
#include <array>

#include <Eigen/Core>

#include "core/constants.hpp"
#include "core/enum_names.hpp"
#include "core/random_stream.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

/// How the flight software knows its attitude (the choice of sensors.attitude.estimator; each is a
/// line of estimation/estimator_registry.cpp): the truth plus white noise, or determined on board
/// from the sensors with the loop's own field model and the solar ephemeris as references.
enum class EstimatorKind { kTruthPlusNoise, kTriad, kQuest, kMekf };
inline constexpr std::array<EnumName<EstimatorKind>, 4> kEstimatorKindNames{{{EstimatorKind::kTruthPlusNoise, "truth_plus_noise"},
                                                                             {EstimatorKind::kTriad, "triad"},
                                                                             {EstimatorKind::kQuest, "quest"},
                                                                             {EstimatorKind::kMekf, "mekf"}}};

struct AttitudeKnowledgeConfig {   // section `sensors.attitude`
  EstimatorKind estimator{EstimatorKind::kTruthPlusNoise};
  bool estimator_given{false};
  double noise_rad{0.0};           ///< truth_plus_noise: 1σ per Euler angle [rad]
  // Determination from vectors (triad, quest, mekf).
  double magnetometer_sigma_rad{1.0 * kDegToRad};  ///< 1σ direction error of the magnetometer reading [rad]
  /// magnetometer_sigma_deg: from_noise — σ = sensors.magnetometer.noise_nT / |reading| at each sample
  /// (the direction error of white noise σ_B per axis, to first order in σ_B/|B|).
  bool magnetometer_sigma_from_noise{false};
  double sun_sensor_sigma_rad{1.0 * kDegToRad};    ///< 1σ direction error of the sun sensor reading [rad]
  /// Expected direction error of an on-board model that is not the truth, added in quadrature to the
  /// magnetometer σ of loops whose reference is such a model (0 = none) [rad].
  double model_error_sigma_rad{0.0};
  // The MEKF's model of its gyro and its initial uncertainty.
  double gyro_arw_deg_per_sqrt_h{0.01};            ///< σ_v the filter assumes [°/√h]
  double gyro_rrw_deg_per_h_1p5{0.1};              ///< σ_u the filter assumes [°/h^1.5]
  double initial_bias_sigma_rad_s{10.0 * kDegToRad / 3600.0};  ///< 1σ of the initial bias estimate [rad/s]
  double initial_attitude_sigma_rad{5.0 * kDegToRad};          ///< 1σ of the a-priori attitude [rad]

  bool DeterminesFromVectors() const { return estimator != EstimatorKind::kTruthPlusNoise; }

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Enum("estimator", estimator, kEstimatorKindNames).Given(&estimator_given)
          .Doc("truth_plus_noise (default), or on-board determination: triad, quest (magnetometer + sun sensor), "
               "mekf (gyro-driven); references: the loop's own field model and the solar ephemeris"));
    v.When(estimator == EstimatorKind::kTruthPlusNoise, "estimator: truth_plus_noise", [&] {
      v(Number("noise_deg", noise_rad).Unit(units::kDegrees).In(Range::Closed(0, 10))
            .Doc("white Gaussian noise per estimated Euler angle"));
    });
    v.When(DeterminesFromVectors(), "estimator: triad, quest or mekf", [&] {
      v(NumberOrKeyword("magnetometer_sigma_deg", magnetometer_sigma_rad, "from_noise", magnetometer_sigma_from_noise)
            .Unit(units::kDegrees).In(Range::LeftOpen(0, 90))
            .Doc("1σ direction error the estimator assigns to the magnetometer reading; from_noise: "
                 "sensors.magnetometer.noise_nT / |reading| at each sample"));
      v(Number("sun_sensor_sigma_deg", sun_sensor_sigma_rad).Unit(units::kDegrees).In(Range::LeftOpen(0, 90))
            .Doc("1σ direction error the estimator assigns to the sun sensor reading"));
      v(Number("model_error_deg", model_error_sigma_rad).Unit(units::kDegrees).In(Range::Closed(0, 90))
            .Doc("expected direction error of an on-board model other than the truth, added in quadrature to "
                 "magnetometer_sigma_deg in those loops (0 = none)"));
    });
    v.When(estimator == EstimatorKind::kMekf, "estimator: mekf", [&] {
      v(Number("gyro_arw_deg_per_sqrt_h", gyro_arw_deg_per_sqrt_h).Unit({"°/√h", 1.0}).In(Range::Closed(0, 100))
            .Doc("the angle random walk the filter assumes (set it to sensors.gyro's for a consistent filter)"));
      v(Number("gyro_rrw_deg_per_h_1p5", gyro_rrw_deg_per_h_1p5).Unit({"°/h^1.5", 1.0}).In(Range::Closed(0, 1e6))
            .Doc("the rate random walk the filter assumes"));
      v(Number("initial_bias_sigma_deg_h", initial_bias_sigma_rad_s).Unit({"°/h", kDegToRad / 3600.0})
            .In(Range::LeftOpen(0, 41252)).Doc("1σ of the initial bias estimate (0) per axis"));
      v(Number("initial_attitude_sigma_deg", initial_attitude_sigma_rad).Unit(units::kDegrees).In(Range::LeftOpen(0, 90))
            .Doc("1σ per axis of the a-priori attitude used when TRIAD cannot initialise at t = 0"));
    });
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
