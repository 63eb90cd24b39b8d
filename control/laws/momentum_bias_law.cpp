#include "momentum_bias_law.hpp"

#include "core/attitude.hpp"

namespace magsim {

Eigen::Quaterniond EstimatedQ_OB(const Measurement& m) {
  // R_BO maps O-coordinates to B-coordinates, so q_OB is the quaternion of its transpose (the
  // quaternion law builds its orbital-target q_OB the same way).
  const Eigen::Vector3d& a = m.attitude_est_rad;
  const Eigen::Matrix3d R_BO = R_BO_Nonlinear(EulerAngles321{a.x(), a.y(), a.z()});
  return Eigen::Quaterniond(Eigen::Matrix3d(R_BO.transpose()));
}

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
