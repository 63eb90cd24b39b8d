#include "flight_modes.hpp"

#include "core/check.hpp"

namespace magsim {

FlightModesLaw::FlightModesLaw(ModeSequencer sequencer, std::vector<std::unique_ptr<ControlLaw>> laws,
                               std::optional<WheelUnloading> unloading)
    : sequencer_(std::move(sequencer)), laws_(std::move(laws)), unloading_(unloading) {
  MAGSIM_CHECK(laws_.size() == sequencer_.modes().size(), "one law per flight mode");
}

LawOutput FlightModesLaw::Sample(const Measurement& m, const Eigen::Vector3d& command_rad, double time_s) {
  const bool changed = sequencer_.Update(sample_++, m);
  ControlLaw& law = *laws_[sequencer_.active()];
  if (changed) law.Restart(m);
  if (!unloading_ || sequencer_.active_spec().law->role != LawRole::kPointing) return law.Sample(m, command_rad, time_s);
  const UnloadingCommand u = unloading_->Sample(m.wheel_momentum_Nms, m.B_used_B_T, command_rad);
  LawOutput out = u.has_reference_offset ? law.Sample(m, command_rad + u.reference_offset_rad, time_s)
                                         : law.Sample(m, command_rad, time_s);
  out.m_direct_B_Am2 = u.m_direct_B_Am2;
  out.has_direct_dipole = u.has_direct_dipole;
  return out;
}

void FlightModesLaw::Restart(const Measurement& /*m*/) {
  MAGSIM_CHECK(false, "a mode switch is the loop's law, never a mode's law");
}

}  // namespace magsim
