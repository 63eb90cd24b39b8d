#pragma once
/// The signal between the sensing stage and the flight software of one loop (ARCHITECTURE.md "per
/// loop"): what the on-board computer knows at a control sample. Everything the control law and the
/// allocation read comes from here; the plant and the metrics use the truth instead.
#include <Eigen/Core>

namespace magsim {

struct Measurement {
  Eigen::Vector3d attitude_est_rad{Eigen::Vector3d::Zero()};  ///< estimated roll, pitch, yaw of B relative to O [rad]
  Eigen::Matrix3d R_BI_est{Eigen::Matrix3d::Identity()};      ///< inertial → body with the estimated attitude [-]
  Eigen::Vector3d w_BI_B_rad_s{Eigen::Vector3d::Zero()};      ///< body rate w_BI_B (no gyro model: the truth) [rad/s]
  Eigen::Vector3d b_meas_B_T{Eigen::Vector3d::Zero()};        ///< magnetometer reading in body axes [T]
  /// The field the allocation uses, in body axes [T]: the on-board model rotated with R_BI_est, or the
  /// magnetometer reading (loop key `field`). NaN for a loop without an allocation.
  Eigen::Vector3d B_used_B_T{Eigen::Vector3d::Zero()};
};

}  // namespace magsim
