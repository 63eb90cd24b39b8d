#pragma once
/// Actuator models of the paper's configuration (Section 4.5): magnetic torque rods on x_B and z_B,
/// one reaction wheel on y_B. Turns commanded dipole and wheel torque into what the hardware delivers:
///   rods:  (m_x, m_z) scaled down together by the worst ratio |m_i| / max so the direction is kept
///          (a per-axis clip would rotate the torque, which the allocation did not ask for);
///   wheel: τ_w clipped to ±max torque; at/over ±max momentum a τ_w that would push |h_w| further
///          (ḣ_w = −τ_w) is set to 0;
///   torque on the body: τ_B = m_B × B_true_B + τ_w ŷ_B (paper Eq. 2 plus the wheel reaction).
#include <limits>

#include <Eigen/Core>

namespace magsim {

struct ActuatorLimits {
  double max_rod_dipole_Am2{std::numeric_limits<double>::infinity()};   ///< per rod, x and z [A·m²]
  double max_wheel_torque_Nm{std::numeric_limits<double>::infinity()};  ///< |τ_w| limit [N·m]
  double max_wheel_momentum_Nms{std::numeric_limits<double>::infinity()};  ///< |h_w| limit [N·m·s]
};

/// Throws InputError unless every limit is > 0 (infinity = unlimited). Call once on configuration.
void CheckActuatorLimits(const ActuatorLimits& limits);

struct ActuatorOutput {
  Eigen::Vector3d m_B_Am2;      ///< delivered dipole, y = 0 (no rod on y) [A·m²]
  double tau_wheel_Nm;          ///< delivered wheel motor torque on the body about y_B [N·m]
  Eigen::Vector3d T_mag_B_Nm;   ///< magnetic torque m_B × B_true_B; the plant's external torque [N·m]
  Eigen::Vector3d tau_B_Nm;     ///< total applied body torque T_mag_B + τ_w ŷ (for logs/checks) [N·m]
  bool rod_saturated;           ///< the dipole was scaled down
  bool wheel_saturated;         ///< τ_w was clipped by the torque or the momentum limit
};

/// m_cmd_B_Am2.y() is ignored (there is no y rod). Never throws; inputs are assumed finite.
/// Feed the plant with T_mag_B_Nm (+ disturbances) and tau_wheel_Nm, not with tau_B_Nm, which already
/// contains τ_w ŷ and would count the wheel twice.
ActuatorOutput ApplyActuators(const Eigen::Vector3d& m_cmd_B_Am2, double tau_wheel_cmd_Nm, double wheel_momentum_Nms,
                              const Eigen::Vector3d& B_true_B_T, const ActuatorLimits& limits);

}  // namespace magsim
