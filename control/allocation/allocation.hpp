#pragma once
/// Control allocation for rods on x_B, z_B (cross_product: any of x, y, z) and a wheel on y_B: find m_B = (m_x, 0, m_z) and τ_w with
///   m_B × B_B + τ_w ŷ = T_c_B,   i.e.   A u = T_c with u = (m_x, m_z, τ_w),
///   A = [[0, −B_y, 0], [−B_z, B_x, 1], [B_y, 0, 0]].
/// B_B is the MODEL field in body axes (what the on-board computer believes). Saturation is not done
/// here (dynamics/actuators.hpp ApplyActuators does it). Pure functions, never throw, never NaN/inf
/// for finite inputs.
#include <array>

#include <Eigen/Core>

namespace magsim {

struct AllocationResult {
  Eigen::Vector3d m_B_Am2{Eigen::Vector3d::Zero()};  ///< commanded dipole, y = 0 [A·m²]
  double tau_wheel_Nm{0.0};                          ///< commanded wheel motor torque on the body about y_B [N·m]
  bool near_singular{false};                         ///< |B_y| < fraction · |B|: the solution was regularised
};

/// |B_y| below this fraction of |B| counts as near-singular: Eq. 24's default threshold, and the
/// least-squares allocator's fixed flag.
inline constexpr double kDefaultSingularFraction = 1e-3;

/// Paper Eq. 24 (docs/conventions.md "Closed loop"), the exact inverse of A:
///   m_x = T_c,z / B_y,  m_z = −T_c,x / B_y,  τ_w = T_c,y + (B_x T_c,x + B_z T_c,z) / B_y.
/// A is singular at B_y = 0 (the rods cannot make torque about B). When |B_y| < singular_fraction·|B|,
/// B_y is replaced by ±singular_fraction·|B| (sign of B_y, + for 0) and near_singular is set; the
/// torque then differs from T_c. |B| = 0 returns all zeros with near_singular.
/// Precondition: singular_fraction > 0 (with 0, B_y = 0 would divide by zero); validate it on input.
AllocationResult AllocateEq24(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& B_model_B_T,
                              double singular_fraction = kDefaultSingularFraction);

/// Damped least squares: minimise |A u − T_c|² + λ (m_x² + m_z²), λ = regularization · |B|², by the
/// 3×3 normal equations (LDLT). Equals Eq. 24 up to O(regularization · |B|² / B_y²) relative when
/// B_y is not small; near B_y = 0 it degrades smoothly (bounded dipole) instead of blowing up.
/// near_singular when |B_y| < kDefaultSingularFraction · |B| (fixed). |B| = 0: m = 0 and
/// τ_w = T_c,y (the wheel still works).
/// Precondition: regularization > 0 (≥ 0 works except exactly at B_y = 0, where A is rank 1).
AllocationResult AllocateLeastSquares(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& B_model_B_T,
                                      double regularization = 1e-6);

/// The classic magnetic-only law (as in 42's and most CubeSat ADCS): m = B × T_c / |B|², which makes
/// m × B = T_c − (T_c·b̂) b̂, the part of T_c perpendicular to B (the rods cannot make the rest).
/// rod_axes says which body axes carry a rod; the dipole on an axis without a rod is set to 0 (with a
/// rod missing the torque is then no longer the perpendicular part). The wheel on y_B closes the y
/// component exactly: τ_w = T_c,y − (m × B)_y. |B| = 0 returns m = 0, τ_w = T_c,y and near_singular;
/// otherwise near_singular is never set. Never throws, never NaN/inf for finite inputs.
AllocationResult AllocateCrossProduct(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& B_model_B_T,
                                      const std::array<bool, 3>& rod_axes = {true, true, true});

/// Magnetic torque only (no wheel): m = B × T_c / |B|² (control/laws/magnetic_only.hpp
/// MagneticOnlyDipole_B_Am2), so m × B is the part of T_c perpendicular to B and nothing along B;
/// τ_w = 0 always. For a spacecraft without a wheel (actuators.wheel.present: false) and three rods
/// (the Lovera–Astolfi three-axis law). rod_axes as cross_product: a missing rod's dipole is 0. |B| = 0
/// returns zeros and near_singular. Never throws, never NaN/inf for finite inputs.
AllocationResult AllocatePerpendicular(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& B_model_B_T,
                                       const std::array<bool, 3>& rod_axes = {true, true, true});

}  // namespace magsim
