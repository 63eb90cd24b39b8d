#include "flight_modes.hpp"

namespace magsim {

FlightModes::FlightModes(ModeSequencer sequencer, const BdotParameters& bdot, const RodSet& rods,
                         std::optional<UnloadingParameters> unloading)
    : sequencer_(std::move(sequencer)), bdot_(bdot), rods_(rods), unloading_(unloading) {}

FlightModeDecision FlightModes::Sample(long long j, const FlightModeInputs& in) {
  const bool changed = sequencer_.Update(j, in.rate_inertial_rad_s, in.rate_orbital_rad_s);
  FlightModeDecision d;
  d.law = sequencer_.active_spec().law;
  if (d.law == ModeLaw::kBdot) {
    if (changed) bdot_state_ = BdotState{};
    const BdotOutput out = BdotCommand(bdot_, in.b_B_T, bdot_state_, rods_);
    bdot_state_ = out.next;
    d.m_direct_B_Am2 = out.m_B_Am2;
  } else {
    d.restart_pd = changed;
    if (unloading_) d.m_direct_B_Am2 = UnloadingDipole_B_Am2(*unloading_, in.wheel_momentum_Nms, in.b_unload_B_T);
  }
  return d;
}

}  // namespace magsim
