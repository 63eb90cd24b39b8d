#include "actuators.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>  // cross()

#include "fieldmodels/input_error.hpp"

namespace magsim {

void CheckActuatorLimits(const ActuatorLimits& l) {
  const auto check = [](double value, const char* name) {
    if (!(value > 0.0)) throw InputError(std::string("actuators.") + name + " = " + std::to_string(value) + ": must be > 0");
  };
  check(l.max_rod_dipole_Am2, "max_rod_dipole_Am2");
  check(l.max_wheel_torque_Nm, "max_wheel_torque_Nm");
  check(l.max_wheel_momentum_Nms, "max_wheel_momentum_Nms");
}

ActuatorOutput ApplyActuators(const Eigen::Vector3d& m_cmd_B_Am2, double tau_wheel_cmd_Nm, double wheel_momentum_Nms,
                              const Eigen::Vector3d& B_true_B_T, const ActuatorLimits& limits) {
  ActuatorOutput out;

  // Rods: one common scale keeps the (m_x, m_z) direction.
  const double worst_ratio = std::max(std::fabs(m_cmd_B_Am2.x()), std::fabs(m_cmd_B_Am2.z())) / limits.max_rod_dipole_Am2;
  out.rod_saturated = worst_ratio > 1.0;
  const double rod_scale = out.rod_saturated ? 1.0 / worst_ratio : 1.0;
  out.m_B_Am2 = Eigen::Vector3d(m_cmd_B_Am2.x() * rod_scale, 0.0, m_cmd_B_Am2.z() * rod_scale);

  // Wheel torque limit, then momentum limit (ḣ_w = −τ_w: τ_w < 0 raises h_w).
  double tau_w = std::clamp(tau_wheel_cmd_Nm, -limits.max_wheel_torque_Nm, limits.max_wheel_torque_Nm);
  bool wheel_saturated = tau_w != tau_wheel_cmd_Nm;
  const bool pushes_up = tau_w < 0.0 && wheel_momentum_Nms >= limits.max_wheel_momentum_Nms;
  const bool pushes_down = tau_w > 0.0 && wheel_momentum_Nms <= -limits.max_wheel_momentum_Nms;
  if (pushes_up || pushes_down) {
    tau_w = 0.0;
    wheel_saturated = true;
  }
  out.tau_wheel_Nm = tau_w;
  out.wheel_saturated = wheel_saturated;

  out.T_mag_B_Nm = out.m_B_Am2.cross(B_true_B_T);
  out.tau_B_Nm = out.T_mag_B_Nm + Eigen::Vector3d(0.0, tau_w, 0.0);
  return out;
}

}  // namespace magsim
