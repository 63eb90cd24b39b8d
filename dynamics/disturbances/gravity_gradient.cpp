#include "gravity_gradient.hpp"

#include <Eigen/Geometry>  // cross()

#include "core/constants.hpp"

namespace magsim {

Eigen::Vector3d GravityGradientTorque_B_Nm(const Eigen::Matrix3d& inertia_kgm2, const Eigen::Vector3d& r_B_m) {
  const double r_m = r_B_m.norm();
  const Eigen::Vector3d n_B = r_B_m / r_m;
  return (3.0 * kEarthMu_m3_s2 / (r_m * r_m * r_m)) * n_B.cross(inertia_kgm2 * n_B);
}

}  // namespace magsim
