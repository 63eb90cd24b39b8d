#pragma once
/// The flight-mode stage of one loop's flight software (issue 11): the mode sequencer
/// (mode_sequencer.hpp) plus the laws that command a dipole directly, sampled at the control period.
/// Per control sample j it decides the active mode from the body rates, then
///   bdot mode  m_direct = the B-dot dipole from the reading b_k (bdot.hpp); the pointing torque
///              demand is zero, so the allocation commands no dipole and the wheel holds its speed;
///   pd mode    the caller runs the PD law; m_direct = the unloading dipole (unloading.hpp) when
///              configured, else 0. The caller adds m_direct to the allocated dipole and the rods'
///              limits apply to the sum (dynamics/actuators.hpp).
/// Entering a pd mode asks the caller to restart the PD law's filter (as at t = 0), entering a bdot
/// mode restarts the B-dot history (its first sample commands zero). Never throws after
/// construction; no heap allocation per sample.
#include <optional>

#include <Eigen/Core>

#include "control/bdot.hpp"
#include "control/mode_sequencer.hpp"
#include "control/rod_limits.hpp"
#include "control/unloading.hpp"

namespace magsim {

struct FlightModeInputs {
  Eigen::Vector3d b_B_T;            ///< magnetometer reading (or the field the law is given) in body axes [T]
  double rate_inertial_rad_s;       ///< |w_BI_B| [rad/s]
  double rate_orbital_rad_s;        ///< |w_BO_B| [rad/s]
  double wheel_momentum_Nms;        ///< h_w [N·m·s]
  Eigen::Vector3d b_unload_B_T;     ///< field the unloading law uses, in body axes [T]
};

struct FlightModeDecision {
  ModeLaw law{ModeLaw::kPd};        ///< law of the active mode
  bool restart_pd{false};           ///< a pd mode was entered at this sample: restart the PD filter
  Eigen::Vector3d m_direct_B_Am2{Eigen::Vector3d::Zero()};  ///< dipole commanded directly [A·m²]
};

class FlightModes {
 public:
  /// `sequencer` holds the mode list; bdot is used by bdot modes (gain already resolved);
  /// rods: the rod axes and limits the B-dot law commands within.
  FlightModes(ModeSequencer sequencer, const BdotParameters& bdot, const RodSet& rods,
              std::optional<UnloadingParameters> unloading);

  FlightModeDecision Sample(long long sample, const FlightModeInputs& in);
  const ModeSequencer& sequencer() const { return sequencer_; }

 private:
  ModeSequencer sequencer_;
  BdotParameters bdot_;
  RodSet rods_;
  std::optional<UnloadingParameters> unloading_;
  BdotState bdot_state_;
};

}  // namespace magsim
