#include "allocator.hpp"

#include <Eigen/Geometry>  // cross()

namespace magsim {

AllocationResult AllocateLawOutput(const Allocator& allocator, const LawOutput& law, const Eigen::Vector3d& B_used_B_T,
                                   const RodSet* rod_limits, bool wheel_closes_y) {
  // A law that only commands a dipole (B-dot: no torque demand) needs no allocation: no dipole of its
  // own, no wheel torque (the wheel holds its speed), nothing near-singular.
  if (law.has_direct_dipole && law.T_c_B_Nm.isZero(0.0)) return {law.m_direct_B_Am2, 0.0, false};
  AllocationResult a = allocator.Allocate(law.T_c_B_Nm, B_used_B_T);
  if (law.has_direct_dipole) a.m_B_Am2 += law.m_direct_B_Am2;
  if (rod_limits) {
    a.m_B_Am2 = LimitKeepingDirection(a.m_B_Am2, *rod_limits);
    if (wheel_closes_y) a.tau_wheel_Nm = law.T_c_B_Nm.y() - a.m_B_Am2.cross(B_used_B_T).y();
  }
  return a;
}

}  // namespace magsim
