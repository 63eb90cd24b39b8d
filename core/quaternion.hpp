#pragma once
/// THE quaternion convention of magsim (docs/conventions.md "Frames"). Every other file relies on it.
///
///  * `Eigen::Quaterniond q_AB` is the unit quaternion of the rotation R_AB: v_A = q_AB * v_B
///    = q_AB.toRotationMatrix() * v_B. Hamilton product (Eigen's), composition q_AC = q_AB * q_BC.
///  * Eigen stores the coefficients as (x, y, z, w) in `coeffs()`; its 4-scalar constructor takes
///    (w, x, y, z). To avoid mixing the two orders, nobody reads `coeffs()` by index: integrators and
///    logs use the scalar-first array {w, x, y, z} below.
///  * q and −q are the same rotation: tests compare quaternions up to sign (angularDistance).
#include <array>

#include <Eigen/Geometry>

namespace magsim {

/// Scalar-first storage {w, x, y, z} (the order of Eigen's 4-scalar constructor, not of coeffs()).
using QuaternionWxyz = std::array<double, 4>;

inline QuaternionWxyz ToScalarFirst(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

inline Eigen::Quaterniond FromScalarFirst(const QuaternionWxyz& q_wxyz) {
  return Eigen::Quaterniond(q_wxyz[0], q_wxyz[1], q_wxyz[2], q_wxyz[3]);
}

/// Attitude kinematics q̇_IB = ½ q_IB ⊗ (0, w_BI_B), both in scalar-first order.
/// The rate is in body axes because Ṙ_IB = R_IB [w_BI_B ×]. Not renormalised: the integrator does that.
inline QuaternionWxyz QuaternionDerivative_IB(const QuaternionWxyz& q_IB_wxyz, const Eigen::Vector3d& w_BI_B_rad_s) {
  const double qw = q_IB_wxyz[0], qx = q_IB_wxyz[1], qy = q_IB_wxyz[2], qz = q_IB_wxyz[3];
  const double wx = w_BI_B_rad_s.x(), wy = w_BI_B_rad_s.y(), wz = w_BI_B_rad_s.z();
  // Hamilton product (qw, qv) ⊗ (0, w) = (−qv·w, qw w + qv × w).
  return {0.5 * (-qx * wx - qy * wy - qz * wz), 0.5 * (qw * wx + qy * wz - qz * wy),
          0.5 * (qw * wy + qz * wx - qx * wz), 0.5 * (qw * wz + qx * wy - qy * wx)};
}

}  // namespace magsim
