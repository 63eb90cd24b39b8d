#include "quaternion_attitude_law.hpp"

#include <algorithm>
#include <cmath>

#include "core/attitude.hpp"
#include "core/constants.hpp"

namespace magsim {
namespace {

InertialTargetConfig InertialOf(const QuaternionPdSection& s) {
  const auto& a = s.inertial_attitude_rad;
  // R_RI from 3-2-1 angles of R relative to I, as R_BO from the angles of B relative to O.
  const Eigen::Matrix3d R_RI = R_BO_Nonlinear(EulerAngles321{a[0], a[1], a[2]});
  InertialTargetConfig c;
  c.q_IR = Eigen::Quaterniond(Eigen::Matrix3d(R_RI.transpose())).normalized();
  return c;
}

}  // namespace

QuaternionAttitudeLaw::QuaternionAttitudeLaw(const QuaternionPdSection& s, const Eigen::Matrix3d& inertia_kgm2)
    : law_(s.Law(), inertia_kgm2), target_(s.target) {
  if (target_ == PointingTarget::kInertial) inertial_.emplace(InertialOf(s));
}

LawOutput QuaternionAttitudeLaw::Sample(const Measurement& m, const Eigen::Vector3d& command_rad, double /*time_s*/) {
  QuaternionPdInput in;
  in.w_BI_B_rad_s = m.w_BI_B_rad_s;
  in.wheel_momentum_Nms = m.wheel_momentum_Nms;
  if (target_ == PointingTarget::kInertial) {
    in.q_IB = Eigen::Quaterniond(Eigen::Matrix3d(m.R_BI_est.transpose()));
    in.reference = inertial_->At();
  } else {
    // A new command (or the unloading's pitch offset) rebuilds the offset. The commands' ranges are
    // the target's; a pitch offset on top may leave them, so roll and yaw are wrapped and pitch is
    // held at ±90° (never throws).
    if (!(command_rad == orbital_command_rad_)) {
      OrbitalTargetConfig c;
      c.roll_rad = std::remainder(command_rad.x(), 2.0 * kPi);
      c.pitch_rad = std::clamp(command_rad.y(), -0.5 * kPi, 0.5 * kPi);
      c.yaw_rad = std::remainder(command_rad.z(), 2.0 * kPi);
      orbital_.emplace(c);
      R_RO_ = orbital_->q_OR().conjugate().toRotationMatrix();
      orbital_command_rad_ = command_rad;
    }
    // The law reads only the relative attitude q_RB = q_IR⁻¹ q_IB and body-axis rates, so it is
    // evaluated with O standing in for I: q_OR⁻¹ q_OB is the same q_RB (q_IR = q_IO q_OR), and with
    // w_OI_O = R_BOᵀ (w_BI_B − w_BO_B) the reference rate R_RO w_OI_O gives ω_e = w_BO_B exactly. One
    // matrix-to-quaternion conversion per sample instead of three.
    const Eigen::Matrix3d R_BO = EstimatedR_BO(m);
    in.q_IB = Eigen::Quaterniond(Eigen::Matrix3d(R_BO.transpose()));  // q_OB, as EstimatedQ_OB(m)
    in.reference.q_IR = orbital_->q_OR();
    in.reference.w_RI_R_rad_s = R_RO_ * (R_BO.transpose() * (m.w_BI_B_rad_s - m.w_BO_B_rad_s));
  }
  last_ = law_.Evaluate(in);
  LawOutput out;
  out.T_c_B_Nm = last_.T_c_B_Nm;
  return out;
}

}  // namespace magsim
