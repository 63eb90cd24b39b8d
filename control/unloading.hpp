#pragma once
/// Wheel-momentum unloading by the cross-product law (docs/CONVENTIONS.md "Sensors, laws and orbits"):
///   Δh_B = (h_w − h*) ŷ_B,   m_u_B = + k_u (Δh_B × b_B) / |b_B|²        [A·m²]
/// Sign: the torque is m_u × b = k_u ((Δh × b) × b)/|b|² = −k_u (Δh − b̂ (b̂·Δh)) = −k_u Δh_⊥b, i.e.
/// minus k_u times the part of the momentum error perpendicular to the field (the only part a dipole
/// can act on): applied alone, it changes the total angular momentum by −k_u Δh_⊥b per second, so its
/// y part −k_u (1 − b̂_y²)(h_w − h*) always opposes the error (the textbook cross-product law).
/// With Δh along y, Δh × b = Δh (b_z, 0, −b_x): m_u lies in the x–z plane exactly, so rods on x and
/// z suffice. The caller adds m_u to the pointing dipole and limits the sum.
/// Caveat (measured, README "Flight modes"): a torque is always ⊥ b, so while the pointing law holds
/// all three attitude angles its rods cancel the x and z parts of m_u × b and with them its y part;
/// the momentum then moves only through the attitude deviations the pointing law allows.
/// Inputs: b_B_T is the field the flight software uses, in body axes. Never throws; |b| = 0 gives 0.
#include <Eigen/Core>

namespace magsim {

struct UnloadingParameters {
  double gain_per_s{0.0};             ///< k_u, ≥ 0 [1/s]
  double target_momentum_Nms{0.0};    ///< h*, the wheel's momentum bias [N·m·s]
};

Eigen::Vector3d UnloadingDipole_B_Am2(const UnloadingParameters& params, double wheel_momentum_Nms,
                                      const Eigen::Vector3d& b_B_T);

}  // namespace magsim
