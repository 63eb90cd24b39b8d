#include "flight_modes.hpp"

namespace magsim {

FlightModesLaw::FlightModesLaw(ModeSequencer sequencer, const BdotParameters& bdot, const RodSet& rods,
                               std::optional<WheelUnloading> unloading, std::unique_ptr<PdAttitudeLaw> pd)
    : sequencer_(std::move(sequencer)), bdot_(bdot), rods_(rods), unloading_(unloading), pd_(std::move(pd)) {}

LawOutput FlightModesLaw::Sample(const Measurement& m, const Eigen::Vector3d& command_rad, double time_s) {
  const bool changed = sequencer_.Update(sample_++, m.w_BI_B_rad_s.norm(), m.w_BO_B_rad_s.norm());
  LawOutput out;
  if (sequencer_.active_spec().law == ModeLaw::kBdot) {
    if (changed) bdot_state_ = BdotState{};
    const BdotOutput b = BdotCommand(bdot_, m.b_meas_B_T, bdot_state_, rods_);
    bdot_state_ = b.next;
    out.m_direct_B_Am2 = b.m_B_Am2;
    out.has_direct_dipole = true;
    return out;
  }
  if (changed) pd_->Restart(m.attitude_est_rad);
  if (!unloading_) return pd_->Sample(m, command_rad, time_s);
  const UnloadingCommand u = unloading_->Sample(m.wheel_momentum_Nms, m.B_used_B_T, command_rad);
  out = u.has_reference_offset ? pd_->Sample(m, command_rad + u.reference_offset_rad, time_s)
                               : pd_->Sample(m, command_rad, time_s);
  out.m_direct_B_Am2 = u.m_direct_B_Am2;
  out.has_direct_dipole = u.has_direct_dipole;
  return out;
}

}  // namespace magsim
