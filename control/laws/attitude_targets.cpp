#include "attitude_targets.hpp"

#include <cmath>
#include <string>

#include "control/laws/config_checks.hpp"
#include "core/constants.hpp"

namespace magsim {
namespace {

// The I axis least aligned with u (unit): never within 54.7° of it, so u × axis is well conditioned.
Eigen::Vector3d LeastAlignedAxis(const Eigen::Vector3d& u) {
  const Eigen::Vector3d a = u.cwiseAbs();
  if (a.x() <= a.y() && a.x() <= a.z()) return Eigen::Vector3d::UnitX();
  return a.y() <= a.z() ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
}

}  // namespace

// ---- (a) ---------------------------------------------------------------------------------------

void OrbitalTargetConfig::Validate() const {
  if (form == OffsetForm::kQuaternion) {
    CheckUnitQuaternion(q_OR, "q_OR");
    return;
  }
  CheckRange(roll_rad, -kPi, kPi, "roll_rad", "[−π, π]");
  CheckRange(pitch_rad, -kPi / 2.0, kPi / 2.0, "pitch_rad", "[−π/2, π/2]");
  CheckRange(yaw_rad, -kPi, kPi, "yaw_rad", "[−π, π]");
}

OrbitalTarget::OrbitalTarget(const OrbitalTargetConfig& config) {
  config.Validate();
  if (config.form == OffsetForm::kQuaternion) {
    q_OR_ = config.q_OR.normalized();
    R_RO_ = q_OR_.conjugate().toRotationMatrix();
  } else {
    R_RO_ = R_BO_Nonlinear(EulerAngles321{config.roll_rad, config.pitch_rad, config.yaw_rad});
    q_OR_ = Eigen::Quaterniond(Eigen::Matrix3d(R_RO_.transpose())).normalized();
  }
}

ReferenceAttitude OrbitalTarget::At(const OrbitalFrame& frame) const {
  ReferenceAttitude out;
  const Eigen::Quaterniond q_IO(Eigen::Matrix3d(frame.R_OI.transpose()));
  out.q_IR = (q_IO * q_OR_).normalized();
  out.w_RI_R_rad_s = R_RO_ * frame.w_OI_O_rad_s;
  return out;
}

// ---- (b) ---------------------------------------------------------------------------------------

void InertialTargetConfig::Validate() const { CheckUnitQuaternion(q_IR, "q_IR"); }

InertialTarget::InertialTarget(const InertialTargetConfig& config) {
  config.Validate();
  reference_.q_IR = config.q_IR.normalized();
}

// ---- (c) ---------------------------------------------------------------------------------------

void TwoVectorTargetConfig::Validate() const {
  CheckDirection(primary_axis_B, "primary_axis_B");
  CheckDirection(secondary_axis_B, "secondary_axis_B");
  const double sine = primary_axis_B.normalized().cross(secondary_axis_B.normalized()).norm();
  if (!(sine >= std::sin(1.0 * kDegToRad))) {
    throw InputError("secondary_axis_B: must be at least 1° away from ±primary_axis_B");
  }
}

TwoVectorTarget::TwoVectorTarget(const TwoVectorTargetConfig& config) {
  config.Validate();
  const Eigen::Vector3d t1 = config.primary_axis_B.normalized();
  const Eigen::Vector3d t2 = t1.cross(config.secondary_axis_B).normalized();
  T_.col(0) = t1;
  T_.col(1) = t2;
  T_.col(2) = t1.cross(t2);
}

ReferenceAttitude TwoVectorTarget::At(const PointingDirections& p) const {
  ReferenceAttitude out;
  const double d_norm = p.d_I.norm();
  const bool d_ok = d_norm > 0.0 && std::isfinite(d_norm);
  const Eigen::Vector3d s1 = d_ok ? Eigen::Vector3d(p.d_I / d_norm) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d d_dot = d_ok ? p.d_dot_I_1_s : Eigen::Vector3d::Zero();
  const double d_len = d_ok ? d_norm : 1.0;

  // n = s1 × e with e unnormalised: only the direction of n is used, and ṅ = ṡ1 × e + s1 × ė is
  // then exact for any length of e.
  Eigen::Vector3d e = p.e_I;
  Eigen::Vector3d e_dot = p.e_dot_I_1_s;
  const double e_norm = e.norm();
  const bool e_ok = e_norm > 0.0 && std::isfinite(e_norm);
  out.degraded = !d_ok || !e_ok || s1.cross(e).norm() < kTwoVectorParallelSine * e_norm;
  if (out.degraded) {
    e = LeastAlignedAxis(s1);
    e_dot.setZero();
  }
  const Eigen::Vector3d s1_dot = (d_dot - s1 * s1.dot(d_dot)) / d_len;
  const Eigen::Vector3d n = s1.cross(e);
  const double n_norm = n.norm();
  const Eigen::Vector3d s2 = n / n_norm;
  const Eigen::Vector3d n_dot = s1_dot.cross(e) + s1.cross(e_dot);
  const Eigen::Vector3d s2_dot = (n_dot - s2 * s2.dot(n_dot)) / n_norm;
  const Eigen::Vector3d s3 = s1.cross(s2);
  const Eigen::Vector3d s3_dot = s1_dot.cross(s2) + s1.cross(s2_dot);

  Eigen::Matrix3d S;
  S.col(0) = s1;
  S.col(1) = s2;
  S.col(2) = s3;
  out.q_IR = Eigen::Quaterniond(Eigen::Matrix3d(S * T_.transpose())).normalized();
  const Eigen::Vector3d w_S(s2_dot.dot(s3), s3_dot.dot(s1), s1_dot.dot(s2));
  out.w_RI_R_rad_s = T_ * w_S;
  return out;
}

PointingDirections NadirDirections(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s,
                                   const Eigen::Vector3d& a_I_m_s2) {
  PointingDirections p;
  p.d_I = -r_I_m;
  p.d_dot_I_1_s = -v_I_m_s;
  p.e_I = -r_I_m.cross(v_I_m_s);
  p.e_dot_I_1_s = -r_I_m.cross(a_I_m_s2);
  return p;
}

}  // namespace magsim
