#include "bdot_law.hpp"

namespace magsim {

LawOutput BdotLaw::Sample(const Measurement& m, const Eigen::Vector3d& /*command_rad*/, double /*time_s*/) {
  const BdotOutput b = BdotCommand(params_, m.b_meas_B_T, state_, rods_);
  state_ = b.next;
  LawOutput out;
  out.m_direct_B_Am2 = b.m_B_Am2;
  out.has_direct_dipole = true;
  return out;
}

void BdotLaw::Restart(const Measurement& /*m*/) { state_ = BdotState{}; }

}  // namespace magsim
