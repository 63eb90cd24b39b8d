#pragma once
/// Rod set of the B-dot and unloading laws: one optional torque rod per body axis, each with its own
/// dipole limit. A command is made realisable in two steps, in this order:
///   1. components on axes without a rod are dropped (set to 0);
///   2. if some |m_i| exceeds its limit, the whole vector is scaled by min_i(max_i / |m_i|), so its
///      direction is kept (a per-axis clip would rotate the torque m × B away from the one asked for).
/// Pure functions, never throw, never NaN for finite commands (an infinite limit means unlimited).
#include <array>
#include <limits>

#include <Eigen/Core>

namespace magsim {

struct RodSet {
  std::array<bool, 3> present{true, false, true};  ///< rod on x_B, y_B, z_B (the paper's: x and z) [-]
  Eigen::Vector3d max_dipole_Am2{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())};  ///< per-axis limit, > 0 [A·m²]
};

/// Step 1 only: zeroes the components on axes without a rod.
Eigen::Vector3d DropAxesWithoutRod(const Eigen::Vector3d& m_B_Am2, const RodSet& rods);

/// Steps 1 and 2: drop, then scale the whole vector into the limits (direction preserved).
Eigen::Vector3d LimitKeepingDirection(const Eigen::Vector3d& m_B_Am2, const RodSet& rods);

}  // namespace magsim
