#include "spin_up_law.hpp"

namespace magsim {

SpinUpLaw::SpinUpLaw(const WheelSpinUpConfig& spin_up, const BdotParameters& bdot, const RodSet& rods)
    : spin_up_(spin_up), bdot_(bdot, rods) {
  spin_up_.Validate();
}

LawOutput SpinUpLaw::Sample(const Measurement& m, const Eigen::Vector3d& command_rad, double time_s) {
  LawOutput out = bdot_.Sample(m, command_rad, time_s);  // the direct dipole, no torque demand
  out.T_c_B_Nm = Eigen::Vector3d(0.0, SpinUpWheelTorque_Nm(spin_up_, m.wheel_momentum_Nms), 0.0);
  return out;
}

void SpinUpLaw::Restart(const Measurement& m) { bdot_.Restart(m); }

}  // namespace magsim
