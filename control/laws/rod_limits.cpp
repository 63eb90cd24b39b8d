#include "rod_limits.hpp"

#include <algorithm>
#include <cmath>

namespace magsim {

Eigen::Vector3d DropAxesWithoutRod(const Eigen::Vector3d& m_B_Am2, const RodSet& rods) {
  Eigen::Vector3d out = m_B_Am2;
  for (int i = 0; i < 3; ++i) {
    if (!rods.present[i]) out[i] = 0.0;
  }
  return out;
}

Eigen::Vector3d LimitKeepingDirection(const Eigen::Vector3d& m_B_Am2, const RodSet& rods) {
  const Eigen::Vector3d m = DropAxesWithoutRod(m_B_Am2, rods);
  double worst_ratio = 0.0;  // max_i |m_i| / max_i; an infinite limit gives 0
  for (int i = 0; i < 3; ++i) {
    if (rods.present[i]) worst_ratio = std::max(worst_ratio, std::fabs(m[i]) / rods.max_dipole_Am2[i]);
  }
  return worst_ratio > 1.0 ? Eigen::Vector3d(m / worst_ratio) : m;
}

}  // namespace magsim
