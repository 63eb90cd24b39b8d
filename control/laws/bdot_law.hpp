#pragma once
/// B-dot detumbling (bdot.hpp) as a control law: no torque demand, the dipole commanded directly
/// (LawOutput::m_direct), from consecutive magnetometer readings. Entering its mode starts the
/// reading history again, so its first sample commands zero. Never throws.
#include "control/laws/bdot.hpp"
#include "control/laws/control_law.hpp"
#include "control/laws/rod_limits.hpp"

namespace magsim {

class BdotLaw final : public ControlLaw {
 public:
  BdotLaw(const BdotParameters& params, const RodSet& rods) : params_(params), rods_(rods) {}
  LawOutput Sample(const Measurement& m, const Eigen::Vector3d& command_rad, double time_s) override;
  void Restart(const Measurement& m) override;

 private:
  BdotParameters params_;
  RodSet rods_;
  BdotState state_;
};

}  // namespace magsim
