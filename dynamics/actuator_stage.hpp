#pragma once
/// The actuator stage of a loop: held commands → what the hardware delivers this step, against the
/// TRUE field in body axes (docs/architecture.md "per loop"). Two variants, chosen once at setup:
///   IdealActuators   the commanded torque T_c is applied as it is (the paper's `ideal` loop);
///   RodWheelActuators rods and wheel through ApplyActuators (actuators.hpp) with duty cycling: the
///                    rods are on for the first duty·T_s of each control period T_s and off for the
///                    rest. The step k of a period (steps of dt, T_s = R·dt) is on for the fraction
///                    clamp(duty·R − k, 0, 1), and the step's mean dipole drives the plant, so the mean
///                    dipole over a period is duty × the (limited) command. The command is NOT scaled
///                    up by 1/duty: the allocation asked for a torque, and a dipole it did not ask for
///                    could exceed the limits; a duty-cycled loop therefore delivers duty × T_c on
///                    average, and the feedback law makes up the difference.
/// Never throws after construction.
#include <Eigen/Core>

#include "dynamics/actuators.hpp"

namespace magsim {

struct ActuatorCommand {
  Eigen::Vector3d T_c_B_Nm{Eigen::Vector3d::Zero()};    ///< law's torque demand (used by IdealActuators) [N·m]
  Eigen::Vector3d m_cmd_B_Am2{Eigen::Vector3d::Zero()}; ///< commanded rod dipoles [A·m²]
  double tau_wheel_cmd_Nm{0.0};                         ///< commanded wheel motor torque about y_B [N·m]
};

class ActuatorStage {
 public:
  virtual ~ActuatorStage() = default;
  /// step_in_period: 0 at a control sample, then 1 … R−1. wheel_momentum_Nms: h_w now [N·m·s].
  virtual ActuatorOutput Apply(const ActuatorCommand& command, double wheel_momentum_Nms,
                               const Eigen::Vector3d& B_true_B_T, long long step_in_period) const = 0;
};

class IdealActuators final : public ActuatorStage {
 public:
  ActuatorOutput Apply(const ActuatorCommand& command, double wheel_momentum_Nms, const Eigen::Vector3d& B_true_B_T,
                       long long step_in_period) const override;
};

class RodWheelActuators final : public ActuatorStage {
 public:
  /// Throws InputError for bad limits (CheckActuatorLimits). steps_per_period = R ≥ 1; step_s is the
  /// integration step the outputs are held over (the wheel's momentum limit looks one step ahead).
  RodWheelActuators(const ActuatorLimits& limits, long long steps_per_period, double step_s);
  ActuatorOutput Apply(const ActuatorCommand& command, double wheel_momentum_Nms, const Eigen::Vector3d& B_true_B_T,
                       long long step_in_period) const override;
  /// Fraction of step `step_in_period` during which the rods are on [-].
  double OnFraction(long long step_in_period) const;
  /// True when the rods are off at the control sampling instant (duty < 1): the magnetometer, which
  /// samples at the end of the off window, then sees no rod field.
  bool OffWhenSampling() const { return limits_.rod_duty_cycle < 1.0; }

 private:
  ActuatorLimits limits_;
  double on_steps_;  ///< duty · R [steps]
  double step_s_;    ///< integration step [s]
};

}  // namespace magsim
