#pragma once
/// The two signals on either side of the wall between the plant and the flight software of a loop
/// (docs/architecture.md "truth and flight software"):
///   TruthSample  what the plant knows at a control sample. Only sensor stages (sensors/) and the
///                truth-based attitude estimator (estimation/truth_plus_noise.hpp) read it.
///   Measurement  what the loop's on-board computer knows: the sensor readings, the attitude
///                estimate and the field it allocates with. Everything the modes, the control law
///                and the allocation read comes from here; the plant and the metrics use the truth.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/attitude.hpp"

namespace magsim {

/// What a TruthSample's Sun direction refers to when the run does not compute the Sun.
inline const Eigen::Vector3d kNoSunDirection{0.0, 0.0, 0.0};

struct TruthSample {
  const Eigen::Vector3d& attitude_rad;     ///< true roll, pitch, yaw of B relative to O [rad]
  const Eigen::Matrix3d& R_BI;             ///< true inertial → body [-]
  const Eigen::Matrix3d& R_OI;             ///< inertial → orbital [-]
  const Eigen::Matrix3d& R_BO;             ///< true orbital → body, R_BI R_OIᵀ [-]
  const Eigen::Vector3d& w_BI_B_rad_s;     ///< true body rate [rad/s]
  const Eigen::Vector3d& w_OI_O_rad_s;     ///< the orbital frame's rate [rad/s]
  const Eigen::Vector3d& B_true_B_T;       ///< true field in body axes [T]
  double wheel_momentum_Nms;               ///< wheel momentum h_w [N·m·s]
  const Eigen::Vector3d& m_rods_on_B_Am2;  ///< the rods' dipole if on at this instant, else 0 [A·m²]
  double t_s{0.0};                         ///< time of the sample [s]
  /// True unit vector from the satellite to the Sun in body axes [-]; meaningful only when the run
  /// computes the Sun (a sun sensor is configured), zero otherwise.
  const Eigen::Vector3d& sun_B{kNoSunDirection};
  double illuminated_fraction{1.0};        ///< ν ∈ [0, 1] (environment/shadow.hpp); 1 when the Sun is off [-]
};

struct Measurement {
  // Sensor readings (sensors/sensor_suite.hpp; ideal sensors report the truth).
  Eigen::Vector3d b_meas_B_T{Eigen::Vector3d::Zero()};        ///< magnetometer reading in body axes [T]
  Eigen::Vector3d w_BI_B_rad_s{Eigen::Vector3d::Zero()};      ///< body rate w_BI_B (rate sensor) [rad/s]
  double wheel_momentum_Nms{0.0};                             ///< wheel momentum h_w (tachometer) [N·m·s]
  /// Sun sensor (sensors/sun_sensor_stage.hpp): measured unit vector to the Sun in body axes, zero
  /// when invalid (eclipse, outside the FOV, no sun sensor) [-].
  Eigen::Vector3d sun_B{Eigen::Vector3d::Zero()};
  bool sun_valid{false};                                      ///< sun_B holds a valid reading
  bool sun_new{false};                                        ///< sun_B was sampled at this control sample
  // Attitude estimate (estimation/attitude_estimator.hpp).
  Eigen::Vector3d attitude_est_rad{Eigen::Vector3d::Zero()};  ///< estimated roll, pitch, yaw of B relative to O [rad]
  Eigen::Matrix3d R_BI_est{Eigen::Matrix3d::Identity()};      ///< inertial → body with the estimated attitude [-]
  Eigen::Vector3d w_BO_B_rad_s{Eigen::Vector3d::Zero()};      ///< body rate relative to O, w_BI_B − R_BO w_OI_O [rad/s]
  /// The field the allocation uses, in body axes [T]: the on-board model rotated with R_BI_est, or the
  /// magnetometer reading (loop key `field`). NaN for a loop without an allocation.
  Eigen::Vector3d B_used_B_T{Eigen::Vector3d::Zero()};
};

/// R_BO (O → B) of the estimated attitude: R_BO_Nonlinear of attitude_est_rad (core/attitude.hpp).
inline Eigen::Matrix3d EstimatedR_BO(const Measurement& m) {
  const Eigen::Vector3d& a = m.attitude_est_rad;
  return R_BO_Nonlinear(EulerAngles321{a.x(), a.y(), a.z()});
}

/// q_OB (B → O) of the estimated attitude: the quaternion of EstimatedR_BOᵀ. Read by the pointing
/// laws that work relative to O and by the nadir-capture mode exit.
inline Eigen::Quaterniond EstimatedQ_OB(const Measurement& m) {
  return Eigen::Quaterniond(Eigen::Matrix3d(EstimatedR_BO(m).transpose()));
}

}  // namespace magsim
