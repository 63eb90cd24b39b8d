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
  in.q_IB = Eigen::Quaterniond(Eigen::Matrix3d(m.R_BI_est.transpose())).normalized();
  in.w_BI_B_rad_s = m.w_BI_B_rad_s;
  in.wheel_momentum_Nms = m.wheel_momentum_Nms;
  if (target_ == PointingTarget::kInertial) {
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
      orbital_command_rad_ = command_rad;
    }
    const Eigen::Vector3d& a = m.attitude_est_rad;
    const Eigen::Matrix3d R_BO = R_BO_Nonlinear(EulerAngles321{a.x(), a.y(), a.z()});
    OrbitalFrame frame;
    frame.R_OI = R_BO.transpose() * m.R_BI_est;
    frame.w_OI_O_rad_s = R_BO.transpose() * (m.w_BI_B_rad_s - m.w_BO_B_rad_s);
    in.reference = orbital_->At(frame);
  }
  last_ = law_.Evaluate(in);
  LawOutput out;
  out.T_c_B_Nm = last_.T_c_B_Nm;
  return out;
}

}  // namespace magsim
