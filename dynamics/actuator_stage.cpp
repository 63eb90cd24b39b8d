#include "actuator_stage.hpp"

#include <algorithm>

namespace magsim {

ActuatorOutput IdealActuators::Apply(const ActuatorCommand& command, double /*wheel_momentum_Nms*/,
                                     const Eigen::Vector3d& /*B_true_B_T*/, long long /*step_in_period*/) const {
  return {Eigen::Vector3d::Zero(), 0.0, command.T_c_B_Nm, command.T_c_B_Nm, false, false, 0.0};
}

RodWheelActuators::RodWheelActuators(const ActuatorLimits& limits, long long steps_per_period, double step_s)
    : limits_(limits), on_steps_(limits.rod_duty_cycle * static_cast<double>(steps_per_period)), step_s_(step_s) {
  CheckActuatorLimits(limits);
}

double RodWheelActuators::OnFraction(long long k) const {
  if (limits_.rod_duty_cycle == 1.0) return 1.0;
  return std::clamp(on_steps_ - static_cast<double>(k), 0.0, 1.0);
}

ActuatorOutput RodWheelActuators::Apply(const ActuatorCommand& c, double wheel_momentum_Nms,
                                        const Eigen::Vector3d& B_true_B_T, long long step_in_period) const {
  return ApplyActuators(c.m_cmd_B_Am2, c.tau_wheel_cmd_Nm, wheel_momentum_Nms, B_true_B_T, limits_,
                        OnFraction(step_in_period), step_s_);
}

}  // namespace magsim
