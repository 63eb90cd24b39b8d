#include "allocator.hpp"

#include <Eigen/Geometry>  // cross()

namespace magsim {

AllocationResult AllocateLawOutput(const Allocator& allocator, const LawOutput& law, const Eigen::Vector3d& B_used_B_T) {
  // A law that only commands a dipole (B-dot: no torque demand) needs no allocation: no dipole of its
  // own, no wheel torque (the wheel holds its speed), nothing near-singular.
  if (law.has_direct_dipole && law.T_c_B_Nm.isZero(0.0)) return {law.m_direct_B_Am2, 0.0, false};
  AllocationResult a = allocator.Allocate(law.T_c_B_Nm, B_used_B_T);
  if (law.has_direct_dipole) a.m_B_Am2 += law.m_direct_B_Am2;
  return a;
}

AllocationResult RodLimitingAllocator::Allocate(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B) const {
  AllocationResult a = inner_->Allocate(T_c, B);
  a.m_B_Am2 = LimitKeepingDirection(a.m_B_Am2, rods_);
  if (wheel_closes_y_) a.tau_wheel_Nm = T_c.y() - a.m_B_Am2.cross(B).y();
  return a;
}

}  // namespace magsim
