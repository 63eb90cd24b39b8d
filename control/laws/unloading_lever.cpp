#include "unloading_lever.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "core/attitude.hpp"
#include "dynamics/disturbances/gravity_gradient.hpp"
#include "core/constants.hpp"

namespace magsim {

Eigen::Vector3d HoldingTorque_B_Nm(const Eigen::Matrix3d& inertia, double n, const Eigen::Vector3d& e, double h_w) {
  const Eigen::Matrix3d R_BO = R_BO_Nonlinear({e.x(), e.y(), e.z()});
  const Eigen::Vector3d w_BI_B = R_BO * Eigen::Vector3d(0.0, -n, 0.0);
  const double r_m = std::cbrt(kEarthMu_m3_s2 / (n * n));
  const Eigen::Vector3d r_B_m = R_BO * Eigen::Vector3d(0.0, 0.0, -r_m);
  const Eigen::Vector3d H_B = inertia * w_BI_B + Eigen::Vector3d(0.0, h_w, 0.0);
  return w_BI_B.cross(H_B) - GravityGradientTorque_B_Nm(inertia, r_B_m);
}

double PitchUnloadingLever_Nm_rad(const Eigen::Matrix3d& inertia, double n, const Eigen::Vector3d& e) {
  constexpr double kStep_rad = 1e-4;
  const Eigen::Vector3d d(0.0, kStep_rad, 0.0);
  return (HoldingTorque_B_Nm(inertia, n, e + d, 0.0).y() - HoldingTorque_B_Nm(inertia, n, e - d, 0.0).y()) /
         (2.0 * kStep_rad);
}

}  // namespace magsim
