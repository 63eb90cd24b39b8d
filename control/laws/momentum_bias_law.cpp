#include "momentum_bias_law.hpp"

#include "sensors/measurement.hpp"

namespace magsim {

MomentumBiasLaw::MomentumBiasLaw(const MomentumBiasPointingConfig& config) : config_(config) { config_.Validate(); }

LawOutput MomentumBiasLaw::Sample(const Measurement& m, const Eigen::Vector3d& /*command_rad*/, double /*time_s*/) {
  MomentumBiasInput in;
  in.q_OB = EstimatedQ_OB(m);
  in.w_BO_B_rad_s = m.w_BO_B_rad_s;
  last_ = MomentumBiasPointing(config_, in);
  LawOutput out;
  out.T_c_B_Nm = last_.T_c_B_Nm;
  return out;
}

}  // namespace magsim
