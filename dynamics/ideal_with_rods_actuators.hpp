#pragma once
/// The actuator stage of an ideal loop that flies flight modes: a pointing law's torque
/// demand T_c is applied as it is (IdealActuators, the paper's `ideal` loop), but a law that commands
/// a dipole directly (B-dot, control/modes/flight_modes.hpp) cannot be "ideal": a dipole acts only through
/// the field. A non-zero commanded dipole therefore goes through the loop's rods (RodWheelActuators:
/// rod axes, limits, duty cycle) against the TRUE field, with zero wheel torque, so the ideal loop
/// detumbles like the others and then points ideally. A zero dipole (every pd sample, whose demand
/// has no allocation in an ideal loop) is the ideal path, unchanged. Never throws after construction.
#include "dynamics/actuator_stage.hpp"

namespace magsim {

class IdealWithRodsActuators final : public ActuatorStage {
 public:
  /// Throws InputError for bad limits (CheckActuatorLimits). steps_per_period = R ≥ 1; step_s the
  /// integration step.
  IdealWithRodsActuators(const ActuatorLimits& limits, long long steps_per_period, double step_s)
      : rods_(limits, steps_per_period, step_s) {}
  ActuatorOutput Apply(const ActuatorCommand& command, double wheel_momentum_Nms, const Eigen::Vector3d& B_true_B_T,
                       long long step_in_period) const override {
    if (command.m_cmd_B_Am2.isZero(0.0)) return ideal_.Apply(command, wheel_momentum_Nms, B_true_B_T, step_in_period);
    return rods_.Apply({Eigen::Vector3d::Zero(), command.m_cmd_B_Am2, 0.0}, wheel_momentum_Nms, B_true_B_T,
                       step_in_period);
  }

 private:
  IdealActuators ideal_;
  RodWheelActuators rods_;
};

}  // namespace magsim
