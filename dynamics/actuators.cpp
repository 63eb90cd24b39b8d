#include "actuators.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>  // cross()

#include "core/input_error.hpp"

namespace magsim {

void CheckActuatorLimits(const ActuatorLimits& l) {
  const auto fail = [](const std::string& name, double value, const char* rule) {
    throw InputError("actuators." + name + " = " + std::to_string(value) + ": " + rule);
  };
  for (int i = 0; i < 3; ++i) {
    const double m = l.max_rod_dipole_Am2[static_cast<std::size_t>(i)];
    if (!(m > 0.0)) fail("rods.max_dipole_Am2[" + std::to_string(i) + "]", m, "must be > 0");
  }
  if (!(l.max_wheel_torque_Nm > 0.0)) fail("wheel.max_torque_Nm", l.max_wheel_torque_Nm, "must be > 0");
  if (!(l.max_wheel_momentum_Nms > 0.0)) fail("wheel.max_momentum_Nms", l.max_wheel_momentum_Nms, "must be > 0");
  if (!(l.rod_resolution_Am2 >= 0.0) || !std::isfinite(l.rod_resolution_Am2)) {
    fail("rods.resolution_Am2", l.rod_resolution_Am2, "must be finite and ≥ 0");
  }
  if (!(l.rod_duty_cycle > 0.0 && l.rod_duty_cycle <= 1.0)) fail("rods.duty_cycle", l.rod_duty_cycle, "must be in (0, 1]");
  if (!l.rod_axes[0] && !l.rod_axes[1] && !l.rod_axes[2]) fail("rods.axes", 0, "needs at least one rod");
}

ActuatorOutput ApplyActuators(const Eigen::Vector3d& m_cmd_B_Am2, double tau_wheel_cmd_Nm, double wheel_momentum_Nms,
                              const Eigen::Vector3d& B_true_B_T, const ActuatorLimits& limits, double rod_on_fraction,
                              double step_s) {
  ActuatorOutput out;

  // Rods: one common scale keeps the direction. Dividing each |m_i| by its own limit gives the same
  // double as max|m_i| / limit when the limits are equal (rounding is monotonic).
  const std::array<double, 3>& limit = limits.max_rod_dipole_Am2;
  double worst_ratio = 0.0;
  if (limit[0] == limit[1] && limit[1] == limit[2]) {  // one limit for all rods: one division
    double worst = 0.0;
    for (std::size_t a = 0; a < 3; ++a) {
      if (limits.rod_axes[a]) worst = std::max(worst, std::fabs(m_cmd_B_Am2[static_cast<int>(a)]));
    }
    worst_ratio = worst / limit[0];
  } else {
    for (std::size_t a = 0; a < 3; ++a) {
      if (limits.rod_axes[a]) worst_ratio = std::max(worst_ratio, std::fabs(m_cmd_B_Am2[static_cast<int>(a)]) / limit[a]);
    }
  }
  out.rod_saturated = worst_ratio > 1.0;
  const double rod_scale = out.rod_saturated ? 1.0 / worst_ratio : 1.0;
  for (int i = 0; i < 3; ++i) {
    const auto a = static_cast<std::size_t>(i);
    double m = limits.rod_axes[a] ? m_cmd_B_Am2[i] * rod_scale : 0.0;
    // m·(1/ratio) can land one ulp above the limit (30.000000000000004 for 30 A·m²): the limit is hard.
    if (out.rod_saturated) m = std::clamp(m, -limit[a], limit[a]);
    if (limits.rod_resolution_Am2 > 0.0 && limits.rod_axes[a]) {
      const double q = limits.rod_resolution_Am2;
      m = std::round(m / q) * q;
      if (std::fabs(m) > limits.max_rod_dipole_Am2[a]) m -= std::copysign(q, m);  // rounding never exceeds the limit
    }
    out.m_B_Am2[i] = m;
  }
  out.rod_on_fraction = rod_on_fraction;
  if (rod_on_fraction != 1.0) out.m_B_Am2 *= rod_on_fraction;

  // Wheel torque limit, then momentum limit (ḣ_w = −τ_w: τ_w < 0 raises h_w).
  double tau_w = std::clamp(tau_wheel_cmd_Nm, -limits.max_wheel_torque_Nm, limits.max_wheel_torque_Nm);
  bool wheel_saturated = tau_w != tau_wheel_cmd_Nm;
  const bool pushes_up = tau_w < 0.0 && wheel_momentum_Nms >= limits.max_wheel_momentum_Nms;
  const bool pushes_down = tau_w > 0.0 && wheel_momentum_Nms <= -limits.max_wheel_momentum_Nms;
  if (pushes_up || pushes_down) {
    tau_w = 0.0;
    wheel_saturated = true;
  } else if (step_s > 0.0) {
    // The torque is held over the step and ḣ_w = −τ_w exactly, so h_w ends the step at h_w − τ_w·dt:
    // cut τ_w so that it ends at the limit, not beyond it (a hard limit, up to the rounding of the
    // integrator's sum; the next step then starts at the limit and gets no torque that pushes on).
    const double room_up_Nms = limits.max_wheel_momentum_Nms - wheel_momentum_Nms;
    const double room_down_Nms = limits.max_wheel_momentum_Nms + wheel_momentum_Nms;
    if (tau_w < 0.0 && -tau_w * step_s > room_up_Nms) {
      tau_w = -room_up_Nms / step_s;
      wheel_saturated = true;
    } else if (tau_w > 0.0 && tau_w * step_s > room_down_Nms) {
      tau_w = room_down_Nms / step_s;
      wheel_saturated = true;
    }
  }
  out.tau_wheel_Nm = tau_w;
  out.wheel_saturated = wheel_saturated;

  out.T_mag_B_Nm = out.m_B_Am2.cross(B_true_B_T);
  out.tau_B_Nm = out.T_mag_B_Nm + Eigen::Vector3d(0.0, tau_w, 0.0);
  return out;
}

}  // namespace magsim
