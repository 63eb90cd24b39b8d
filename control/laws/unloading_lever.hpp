#pragma once
/// The torque the actuators must supply to HOLD an attitude fixed in the orbital frame O, and the
/// pitch lever the pitch-offset unloading (unloading.hpp) flies on. Frames: docs/conventions.md (O:
/// z_O nadir, y_O = −orbit normal, so w_OI_O = (0, −n, 0) on a circular orbit; 3-2-1 angles of B
/// relative to O).
///
/// Holding torque ("needs"). With the body at rest in O, w_BI_B = R_BO(e)·(0, −n, 0) is constant in
/// B, so Euler's equation with the wheel (rigid_body.hpp), I ẇ = T_act + T_gg − w × (I w + h_w ŷ),
/// gives the actuator torque (rods plus wheel)
///   needs(e) = w_BI_B × (I w_BI_B + h_w ŷ) − T_gg(e),   T_gg from gravity_gradient.hpp at
///   r_B = R_BO(e)·(0, 0, −r), r = (μ/n²)^(1/3).
/// Closed forms to first order (derived by hand, checked in the test): needs = 0 at e = 0 for
/// principal axes along O; roll φ: needs_x = φ (4n²(I_y − I_z) − n h_w); pitch θ: needs_y =
/// 3n²(I_x − I_z) θ; yaw ψ: needs_z = −ψ n (h_w − n(I_y − I_x)).
///
/// Why pitch is the lever. Any allocation that delivers T_c exactly with rods ⊥ b and the y wheel
/// (Eq. 24) has τ_w b_y = T_c·b (dot the torque balance m × b + τ_w ŷ = T_c with b), so while the PD
/// holds an attitude e, τ_w = needs(e)·b/b_y, whatever dipole is added (m × b ⊥ b). A reference
/// offset Δe changes τ_w by (∂needs/∂e Δe)·b/b_y. Roll and yaw act through b_x/b_y and b_z/b_y, which
/// change sign along the orbit (zero orbit average); pitch acts through needs_y·b_y/b_y = needs_y,
/// the same sign everywhere. The lever is therefore L = ∂needs_y/∂θ at the commanded attitude.
///
/// Pure functions; never throw; finite for finite inputs with n > 0.
#include <Eigen/Core>

namespace magsim {

/// inertia_kgm2: body inertia [kg·m²]; mean_motion_rad_s: n of the (circular) orbit [rad/s];
/// attitude_rad: roll, pitch, yaw of B relative to O [rad]; wheel_momentum_Nms: h_w [N·m·s].
/// Returns needs(e) in body axes [N·m].
Eigen::Vector3d HoldingTorque_B_Nm(const Eigen::Matrix3d& inertia_kgm2, double mean_motion_rad_s,
                                   const Eigen::Vector3d& attitude_rad, double wheel_momentum_Nms);

/// L = ∂needs_y/∂θ at attitude_rad [N·m/rad], by a central difference of HoldingTorque_B_Nm with a
/// 1e-4 rad step (truncation ≈ 1e-9 relative). Equals 3n²(I_x − I_z) at e = 0. Independent of h_w
/// (w × h_w ŷ has no y component).
double PitchUnloadingLever_Nm_rad(const Eigen::Matrix3d& inertia_kgm2, double mean_motion_rad_s,
                                  const Eigen::Vector3d& attitude_rad);

}  // namespace magsim
