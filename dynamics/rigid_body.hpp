#pragma once
/// Rigid spacecraft with one reaction wheel on y_B (docs/conventions.md "Closed loop", paper Eq. 1):
///   H_B = I · w_BI_B + h_w ŷ_B
///   I · ẇ_BI_B = T_ext_B + τ_w ŷ_B − w_BI_B × H_B
///   ḣ_w = −τ_w                         (τ_w = wheel motor torque on the body about y_B)
///   q̇_IB = ½ q_IB ⊗ (0, w_BI_B)       (quaternion.hpp)
/// I is the full 3×3 inertia of the spacecraft including the wheel as a rigid part; h_w is the wheel's
/// spin momentum relative to the body. The wheel's own inertia is not modelled (not needed by these
/// equations), so the kinetic energy below is the platform's only.
///
/// Integration: classic RK4 (boost::numeric::odeint::runge_kutta4_classic: the same method as the
/// generic runge_kutta4 without its products with the tableau's zeros), one fixed step per call, inputs
/// held constant over the step (zero-order hold, matching a sampled controller), quaternion
/// renormalised after the step. No heap allocation per step.
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace magsim {

struct RigidBodyState {
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};   ///< attitude, v_I = q_IB * v_B [-]
  Eigen::Vector3d w_BI_B_rad_s{Eigen::Vector3d::Zero()};     ///< body rate relative to I, in B [rad/s]
  double wheel_momentum_Nms{0.0};                             ///< h_w, wheel spin momentum about y_B [N·m·s]
};

/// Integrator state: {q_w, q_x, q_y, q_z (scalar first), w_x, w_y, w_z [rad/s], h_w [N·m·s]}.
using RigidBodyStateVector = std::array<double, 8>;

RigidBodyStateVector PackState(const RigidBodyState& state);
/// Does not renormalise the quaternion (Step does).
RigidBodyState UnpackState(const RigidBodyStateVector& x);

class RigidBodyPlant {
 public:
  /// Throws InputError unless the inertia is finite, symmetric (to 1e-12 relative) and positive definite.
  explicit RigidBodyPlant(const Eigen::Matrix3d& inertia_kgm2);

  /// Advances by dt_s with T_ext_B_Nm (all external torques: magnetic, disturbance, or the ideal
  /// controller torque) and the wheel motor torque τ_w held constant. Do NOT include τ_w ŷ in
  /// T_ext_B_Nm: it enters the body equation here. Throws InputError unless dt_s > 0.
  /// The closed loop steps its bodies together (rigid_body_batch.hpp); this one-body step is the
  /// reference the batch is tested against bit for bit, and the one the physics tests exercise.
  RigidBodyState Step(const RigidBodyState& state, const Eigen::Vector3d& T_ext_B_Nm, double tau_wheel_Nm,
                      double dt_s) const;

  /// The continuous-time right-hand side ẋ = f(x, T_ext_B, τ_w) that Step integrates.
  RigidBodyStateVector Derivative(const RigidBodyStateVector& x, const Eigen::Vector3d& T_ext_B_Nm,
                                  double tau_wheel_Nm) const;
  /// The same on raw storage (8 doubles in the RigidBodyStateVector layout each), for integrators
  /// that keep several bodies in one vector (rigid_body_batch.hpp).
  void DerivativeInto(const double* x, const Eigen::Vector3d& T_ext_B_Nm, double tau_wheel_Nm, double* dxdt) const;

  /// Platform rotational kinetic energy ½ wᵀ I w [J] (wheel spin energy excluded, see above).
  /// Conserved when T_ext = 0 and τ_w = 0, whatever h_w.
  double KineticEnergy_J(const RigidBodyState& state) const;

  /// Total angular momentum H = R_IB (I w + h_w ŷ) in I [N·m·s]; conserved when T_ext = 0.
  Eigen::Vector3d AngularMomentum_I_Nms(const RigidBodyState& state) const;

 private:
  Eigen::Matrix3d inertia_kgm2_;
  Eigen::Matrix3d inverse_inertia_1_kgm2_;  ///< I⁻¹, computed once [1/(kg·m²)]
  /// The inertia given in principal axes (all off-diagonal elements exactly 0, as in every shipped
  /// configuration): Derivative then skips the products with those zeros. Adding an exact 0 to a
  /// nonzero double changes nothing, so both paths give the same bits (tested).
  bool principal_axes_{false};
};

}  // namespace magsim
