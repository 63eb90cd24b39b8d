#include "unloading.hpp"

namespace magsim {

Eigen::Vector3d UnloadingDipole_B_Am2(const UnloadingParameters& p, double h_w, const Eigen::Vector3d& b) {
  const double b2 = b.squaredNorm();
  if (!(b2 > 0.0)) return Eigen::Vector3d::Zero();
  const double dh = h_w - p.target_momentum_Nms;
  // (Δh ŷ) × b written out: the y component is exactly 0.
  return (p.gain_per_s * dh / b2) * Eigen::Vector3d(b.z(), 0.0, -b.x());
}

}  // namespace magsim
