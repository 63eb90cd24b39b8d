#pragma once
/// Wheel spin-up to the bias momentum (momentum_bias.hpp law (a)) as a loop stage: the wheel torque
///   τ_w = clamp(k_s (h_w − h_b), −τ_max, τ_max)
/// from the tachometer reading h_w, demanded as T_c = (0, τ_w, 0), which Eq. 24 and least squares
/// give to the wheel alone (m = 0, τ_w = T_c,y; cross_product shares it with the rods, the sum is
/// still T_c); and B-dot through the rods (bdot.hpp, the `bdot` section's variant and gain) as the
/// direct dipole. Why B-dot alongside: the body takes the reaction −Δh_w ŷ of the spin-up, which
/// would otherwise leave it turning at Δh_w / I_y; B-dot removes that rate while the wheel turns up.
/// Entering its mode starts the B-dot reading history again. Never throws after construction.
#include "control/laws/bdot.hpp"
#include "control/laws/bdot_law.hpp"
#include "control/laws/control_law.hpp"
#include "control/laws/momentum_bias.hpp"
#include "control/laws/rod_limits.hpp"

namespace magsim {

class SpinUpLaw final : public ControlLaw {
 public:
  /// Throws InputError for a spin-up configuration out of range (WheelSpinUpConfig::Validate).
  SpinUpLaw(const WheelSpinUpConfig& spin_up, const BdotParameters& bdot, const RodSet& rods);
  LawOutput Sample(const Measurement& m, const Eigen::Vector3d& command_rad, double time_s) override;
  void Restart(const Measurement& m) override;

 private:
  WheelSpinUpConfig spin_up_;
  BdotLaw bdot_;  ///< the rods' part: the bdot law itself, so both detumbling laws damp alike
};

}  // namespace magsim
