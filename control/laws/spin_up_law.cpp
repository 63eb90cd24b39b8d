#include "spin_up_law.hpp"

namespace magsim {

SpinUpLaw::SpinUpLaw(const WheelSpinUpConfig& spin_up, const BdotParameters& bdot, const RodSet& rods)
    : spin_up_(spin_up), bdot_(bdot), rods_(rods) {
  spin_up_.Validate();
}

LawOutput SpinUpLaw::Sample(const Measurement& m, const Eigen::Vector3d& /*command_rad*/, double /*time_s*/) {
  const BdotOutput b = BdotCommand(bdot_, m.b_meas_B_T, state_, rods_);
  state_ = b.next;
  LawOutput out;
  out.T_c_B_Nm = Eigen::Vector3d(0.0, SpinUpWheelTorque_Nm(spin_up_, m.wheel_momentum_Nms), 0.0);
  out.m_direct_B_Am2 = b.m_B_Am2;
  out.has_direct_dipole = true;
  return out;
}

void SpinUpLaw::Restart(const Measurement& /*m*/) { state_ = BdotState{}; }

}  // namespace magsim
