#pragma once
/// The ideal loop's allocation: nothing to allocate. Its actuators apply the torque demand T_c as it
/// is (dynamics/actuator_stage.hpp, IdealActuators), so the allocation commands no dipole and no
/// wheel torque of its own; a dipole the law commands directly (B-dot) passes through
/// (AllocateLawOutput).
#include "control/allocation/allocator.hpp"

namespace magsim {

class IdentityAllocator final : public Allocator {
 public:
  AllocationResult Allocate(const Eigen::Vector3d& /*T_c_B_Nm*/, const Eigen::Vector3d& /*B_used_B_T*/) const override {
    return {Eigen::Vector3d::Zero(), 0.0, false};
  }
};

}  // namespace magsim
