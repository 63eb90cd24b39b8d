#include "quaternion_pd.hpp"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "control/laws/config_checks.hpp"

namespace magsim {

void CheckInertia(const Eigen::Matrix3d& J, const char* field) {
  const std::string name(field);
  if (!J.allFinite() || !(J.cwiseAbs().maxCoeff() <= 1e6)) {
    throw InputError(name + ": must be finite with every element in [−1e6, 1e6] kg·m²");
  }
  if (!((J - J.transpose()).norm() <= 1e-12 * J.norm())) throw InputError(name + ": must be symmetric");
  if (Eigen::LLT<Eigen::Matrix3d>(J).info() != Eigen::Success) throw InputError(name + ": must be positive definite");
}

void QuaternionPdConfig::Validate() const {
  if (form == QuaternionGainForm::kInertiaScaled) {
    CheckRangeOpenLow(k_1_s2, 0.0, 1.0, "k_1_s2", "(0, 1]");
    CheckRangeOpenLow(c_1_s, 0.0, 10.0, "c_1_s", "(0, 10]");
    return;
  }
  for (int i = 0; i < 3; ++i) {
    CheckRangeOpenLow(K_Nm[i], 0.0, 1e3, "K_Nm", "(0, 1e3] on every axis");
    CheckRangeOpenLow(C_Nms_rad[i], 0.0, 1e4, "C_Nms_rad", "(0, 1e4] on every axis");
  }
}

QuaternionPdLaw::QuaternionPdLaw(const QuaternionPdConfig& config, const Eigen::Matrix3d& inertia_kgm2)
    : J_(inertia_kgm2), compensate_(config.gyroscopic_compensation) {
  config.Validate();
  CheckInertia(inertia_kgm2, "inertia_kgm2");
  if (config.form == QuaternionGainForm::kInertiaScaled) {
    K_ = config.k_1_s2 * J_;
    C_ = config.c_1_s * J_;
  } else {
    K_ = config.K_Nm.asDiagonal();
    C_ = config.C_Nms_rad.asDiagonal();
  }
  K_inv_J_ = K_.inverse() * J_;
  // Case (1): K = k·1. Case (2): compensation and K⁻¹J symmetric (K⁻¹C is then a positive diagonal
  // or a positive multiple of 1 for both gain forms, so its condition always holds).
  const bool scalar_K = (K_ - K_(0, 0) * Eigen::Matrix3d::Identity()).norm() <= 1e-12 * K_.norm();
  const bool symmetric_M = (K_inv_J_ - K_inv_J_.transpose()).norm() <= 1e-12 * K_inv_J_.norm();
  lyapunov_guaranteed_ = scalar_K || (compensate_ && symmetric_M);
}

QuaternionPdOutput QuaternionPdLaw::Evaluate(const QuaternionPdInput& in) const {
  QuaternionPdOutput out;
  Eigen::Quaterniond q_RB = in.reference.q_IR.conjugate() * in.q_IB;
  // The shorter rotation: sign(q_e,4) with sign(0) = +1.
  if (q_RB.w() < 0.0) q_RB = Eigen::Quaterniond(-q_RB.w(), -q_RB.x(), -q_RB.y(), -q_RB.z());
  out.q_RB = q_RB;
  const Eigen::Vector3d w_r = q_RB.conjugate() * in.reference.w_RI_R_rad_s;  // R_BR ω_RI_R
  out.w_BR_B_rad_s = in.w_BI_B_rad_s - w_r;
  const Eigen::Vector3d q_vec = q_RB.vec();
  out.T_c_B_Nm = -K_ * q_vec - C_ * out.w_BR_B_rad_s;
  if (compensate_) {
    const Eigen::Vector3d& w = in.w_BI_B_rad_s;
    const Eigen::Vector3d H = J_ * w + Eigen::Vector3d(0.0, in.wheel_momentum_Nms, 0.0);
    out.T_c_B_Nm += w.cross(H) - J_ * out.w_BR_B_rad_s.cross(w_r);
  }
  out.error_angle_rad = 2.0 * std::atan2(q_vec.norm(), q_RB.w());
  return out;
}

double QuaternionPdLaw::Lyapunov(const QuaternionPdOutput& o) const {
  return 0.5 * o.w_BR_B_rad_s.dot(K_inv_J_ * o.w_BR_B_rad_s) + 2.0 * (1.0 - o.q_RB.w());
}

}  // namespace magsim
