#pragma once
/// 3-2-1 Euler angles of the body frame B relative to the orbital frame O and the matrices R_BO
/// (docs/conventions.md "Attitude angles"; paper Section 3, Eqs. 21-22).
///
/// Sequence: yaw ψ about z_O, then pitch θ about the new y, then roll φ about the new x, so
///   R_BO = R1(φ) · R2(θ) · R3(ψ)   (passive elementary rotations, elementary_rotations.hpp).
/// The same functions serve any pair of frames (e.g. B relative to I in single-axis tests).
#include <Eigen/Core>

#include "core/constants.hpp"

namespace magsim {

/// A difference of two angles in (−2π, 2π) brought back into (−π, π]; cheaper than std::remainder,
/// which showed up at 9 % of a closed-loop run's profile. Precondition: |a| < 3π.
inline double WrapPi(double a) {
  if (a > kPi) return a - 2.0 * kPi;
  if (a <= -kPi) return a + 2.0 * kPi;
  return a;
}

struct EulerAngles321 {
  double roll_rad{0.0};   ///< φ, third rotation, about the twice-rotated x axis [rad]
  double pitch_rad{0.0};  ///< θ, second rotation, about the once-rotated y axis [rad]
  double yaw_rad{0.0};    ///< ψ, first rotation, about z_O [rad]
};

/// Exact orbital → body rotation R_BO = R1(φ) R2(θ) R3(ψ) (v_B = R_BO · v_O).
Eigen::Matrix3d R_BO_Nonlinear(const EulerAngles321& angles);

/// Small-angle R_BO ≈ I + [[0, ψ, −θ], [−ψ, 0, φ], [θ, −φ, 0]]: first-order Taylor term of
/// R_BO_Nonlinear; not orthogonal, error O(angle²).
Eigen::Matrix3d R_BO_Linearized(const EulerAngles321& angles);

/// Paper Eq. 21 exactly as printed. It is R_BO_Nonlinear(...)ᵀ (body → orbital), see
/// docs/conventions.md "Known discrepancies". Only for reproducing the paper's Table 4.
Eigen::Matrix3d R_BO_PaperPrintedNonlinear(const EulerAngles321& angles);

/// Paper Eq. 22 exactly as printed (= R_BO_Linearized(...)ᵀ). Only for reproducing Table 4.
Eigen::Matrix3d R_BO_PaperPrintedLinearized(const EulerAngles321& angles);

/// Inverse of R_BO_Nonlinear for a rotation matrix: φ, ψ ∈ (−π, π], θ ∈ [−π/2, π/2].
/// θ = −asin(R(0,2)) with the argument clamped to [−1, 1] so round-off never produces NaN.
/// At gimbal lock (|cos θ| < 1e-12) only φ − ψ (θ = +π/2) or φ + ψ (θ = −π/2) is defined; it is
/// returned as roll, with yaw = 0.
EulerAngles321 Euler321From_R_BO(const Eigen::Matrix3d& R_BO);

}  // namespace magsim
