#pragma once
/// Pitch-momentum-bias pointing (momentum_bias.hpp laws (b) and (c)) as a loop stage: from the
/// estimate, e = 2 q_OB,vec and ω = w_BO_B, the torque demand
///   T_x = −d ω_x − σ h e_z,   T_y = −k_θ e_y − d_θ ω_y,   T_z = −d ω_z + σ h e_x,   h = |h_b|,
/// which the allocation turns into x/z rod dipoles for roll/yaw and wheel torque for pitch (Eq. 24:
/// the wheel also cancels the rods' y torque; magnetic-only methods make the part of T_c across B).
/// The target is nadir (B = O): `commands` are not followed, since a bias wheel holds the body's
/// y axis on the orbit normal and only the nadir attitude is the law's equilibrium.
/// Stateless: Restart does nothing. Never throws after construction; finite for finite inputs.
#include <Eigen/Geometry>

#include "control/laws/control_law.hpp"
#include "control/laws/momentum_bias.hpp"

namespace magsim {

class MomentumBiasLaw final : public ControlLaw {
 public:
  /// Throws InputError for gains out of range (MomentumBiasPointingConfig::Validate).
  explicit MomentumBiasLaw(const MomentumBiasPointingConfig& config);
  LawOutput Sample(const Measurement& m, const Eigen::Vector3d& command_rad, double time_s) override;
  void Restart(const Measurement& /*m*/) override {}
  /// The last sample's demand and error e = 2 q_OB,vec (momentum_bias.hpp).
  const MomentumBiasOutput& last() const { return last_; }

 private:
  MomentumBiasPointingConfig config_;
  MomentumBiasOutput last_;
};

}  // namespace magsim
