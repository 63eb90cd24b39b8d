#pragma once
/// The flight-mode switch of one loop's flight software (issue 11) as a control-law stage
/// (control_law.hpp): the mode sequencer (mode_sequencer.hpp) picks the active mode at every control
/// sample j from the measured body rate, then the law of that mode runs:
///   bdot mode  LawOutput{T_c = 0, m_direct = the B-dot dipole from the magnetometer reading b_k
///              (bdot.hpp)}: no torque demand, so the allocation commands no dipole of its own and the
///              wheel holds its speed (zero wheel torque);
///   pd mode    the PD law (pd_attitude_law.hpp) gives T_c, with the unloading's reference offset
///              (unloading.hpp, method pitch_offset) added to the command; m_direct = the
///              cross-product unloading dipole from the field the allocation uses (method
///              cross_product). The allocation adds m_direct to its dipole and the rods' limits apply
///              to the sum (actuators.hpp). Without unloading, the PD law alone.
/// Entering a pd mode restarts the PD law's filter as at t = 0 (from the estimated attitude of that
/// sample); entering a bdot mode restarts the B-dot history (its first sample commands zero).
/// Inputs: Measurement::b_meas_B_T, w_BI_B_rad_s, w_BO_B_rad_s (rates as the exit frames need),
/// B_used_B_T and wheel_momentum_Nms. Never throws after construction; no heap allocation per sample.
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "control/bdot.hpp"
#include "control/control_law.hpp"
#include "control/mode_sequencer.hpp"
#include "control/pd_attitude_law.hpp"
#include "control/rod_limits.hpp"
#include "control/unloading.hpp"

namespace magsim {

class FlightModesLaw final : public ControlLaw {
 public:
  /// `sequencer` holds the mode list; `bdot` is flown in bdot modes (gain already resolved) within
  /// `rods`; `unloading` runs in pd modes (none: no unloading); `pd` is the pointing law.
  FlightModesLaw(ModeSequencer sequencer, const BdotParameters& bdot, const RodSet& rods,
                 std::optional<WheelUnloading> unloading, std::unique_ptr<PdAttitudeLaw> pd);

  /// Samples must come in order, one per control period (the sequencer counts them).
  LawOutput Sample(const Measurement& measurement, const Eigen::Vector3d& command_rad, double time_s) override;
  const ModeSequencer& sequencer() const { return sequencer_; }

 private:
  ModeSequencer sequencer_;
  BdotParameters bdot_;
  RodSet rods_;
  std::optional<WheelUnloading> unloading_;
  std::unique_ptr<PdAttitudeLaw> pd_;
  BdotState bdot_state_;
  long long sample_{0};  ///< index j of the next control sample
};

}  // namespace magsim
