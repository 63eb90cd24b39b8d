#include "acquisition_exit.hpp"

#include <cmath>

namespace magsim {

bool SpinUpCondition(double tolerance_fraction, double wheel_momentum_Nms, double bias_momentum_Nms) {
  return std::fabs(wheel_momentum_Nms - bias_momentum_Nms) <= tolerance_fraction * std::fabs(bias_momentum_Nms);
}

bool CaptureCondition(double pointing_rad, double rate_below_rad_s, const Eigen::Quaterniond& q_OB,
                      const Eigen::Vector3d& w_BO_B_rad_s) {
  return AxisPointingError_rad(q_OB, Eigen::Vector3d::UnitZ()) <= pointing_rad && w_BO_B_rad_s.norm() < rate_below_rad_s;
}

double AxisPointingError_rad(const Eigen::Quaterniond& q_RB, const Eigen::Vector3d& axis_B) {
  const Eigen::Vector3d a = axis_B.normalized();
  const Eigen::Vector3d a_R = q_RB * a;  // the body axis in R; the reference's own axis is a
  return std::atan2(a.cross(a_R).norm(), a.dot(a_R));
}

}  // namespace magsim
