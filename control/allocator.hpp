#pragma once
/// The allocation stage of a loop: the law's torque demand T_c (control/control_law.hpp) and the
/// field the loop uses (B_used_B: its on-board model rotated with the estimated attitude, or its
/// magnetometer reading) → commanded rod dipoles and wheel torque, plus the law's direct dipole
/// (B-dot, unloading) when it has one. The method (eq24 | least_squares | cross_product, see
/// allocation.hpp) is chosen once at setup. Never throws after construction.
#include <array>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "control/allocation.hpp"
#include "control/control_law.hpp"

namespace magsim {

struct AllocationConfig {              // section `allocation`
  std::string method{"eq24"};          ///< eq24 | least_squares | cross_product
  double singular_fraction{kDefaultSingularFraction};  ///< eq24: |B_y| below this fraction of |B| is near-singular [-]
  double regularization{1e-6};         ///< least_squares: λ = regularization·|B|² [-]
};

class Allocator {
 public:
  virtual ~Allocator() = default;
  /// T_c_B_Nm: torque demand [N·m]; B_used_B_T: the loop's field in body axes [T].
  virtual AllocationResult Allocate(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& B_used_B_T) const = 0;
};

/// Throws std::invalid_argument for an unknown method (the loader has validated it before).
/// rod_axes: which body axes carry a rod (used by cross_product; eq24 and least_squares use x and z).
std::unique_ptr<Allocator> MakeAllocatorFromConfig(const AllocationConfig& config, const std::array<bool, 3>& rod_axes);

/// The stage: allocates law.T_c_B_Nm and adds law.m_direct_B_Am2 when the law has a direct dipole.
AllocationResult AllocateLawOutput(const Allocator& allocator, const LawOutput& law, const Eigen::Vector3d& B_used_B_T);

}  // namespace magsim
