#include "allocation.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>  // cross()

#include "control/laws/magnetic_only.hpp"

namespace magsim {
AllocationResult AllocateEq24(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B, double singular_fraction) {
  AllocationResult out;
  const double B_norm = B.norm();
  if (!(B_norm > 0.0)) {
    out.near_singular = true;
    return out;
  }
  double B_y = B.y();
  const double threshold = singular_fraction * B_norm;
  if (std::fabs(B_y) < threshold) {
    B_y = B_y >= 0.0 ? threshold : -threshold;  // −0.0 >= 0 is true: + for any zero
    out.near_singular = true;
  }
  out.m_B_Am2 = Eigen::Vector3d(T_c.z() / B_y, 0.0, -T_c.x() / B_y);
  out.tau_wheel_Nm = T_c.y() + (B.x() * T_c.x() + B.z() * T_c.z()) / B_y;
  return out;
}

AllocationResult AllocateLeastSquares(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B, double regularization) {
  AllocationResult out;
  const double B_norm = B.norm();
  if (!(B_norm > 0.0)) {
    // No field: only the wheel acts (A u = τ_w ŷ), so τ_w = T_c,y minimises the cost and the
    // regularised dipole is 0.
    out.tau_wheel_Nm = T_c.y();
    out.near_singular = true;
    return out;
  }
  out.near_singular = std::fabs(B.y()) < kDefaultSingularFraction * B_norm;
  // Solve in the unit field b = B/|B| with scaled dipoles m' = m |B| [N·m]: A(B) u = A(b) u' exactly,
  // and λ m² = regularization · m'². Without it the normal matrix mixes entries ~|B|² ≈ 1e-9 T² with 1
  // (the wheel column) and LDLT would lose digits to scaling.
  const Eigen::Vector3d b = B / B_norm;
  Eigen::Matrix3d A;
  A << 0.0, -b.y(), 0.0,  //
      -b.z(), b.x(), 1.0,  //
      b.y(), 0.0, 0.0;
  Eigen::Matrix3d normal = A.transpose() * A;
  normal(0, 0) += regularization;
  normal(1, 1) += regularization;
  const Eigen::Vector3d u_scaled = normal.ldlt().solve(A.transpose() * T_c);
  out.m_B_Am2 = Eigen::Vector3d(u_scaled(0) / B_norm, 0.0, u_scaled(1) / B_norm);
  out.tau_wheel_Nm = u_scaled(2);
  return out;
}

AllocationResult AllocateCrossProduct(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B,
                                      const std::array<bool, 3>& rod_axes) {
  AllocationResult out;
  const double B_norm2 = B.squaredNorm();
  if (!(B_norm2 > 0.0)) {
    out.tau_wheel_Nm = T_c.y();
    out.near_singular = true;
    return out;
  }
  Eigen::Vector3d m = B.cross(T_c) / B_norm2;
  for (int i = 0; i < 3; ++i) {
    if (!rod_axes[static_cast<std::size_t>(i)]) m[i] = 0.0;
  }
  out.m_B_Am2 = m;
  out.tau_wheel_Nm = T_c.y() - m.cross(B).y();
  return out;
}

AllocationResult AllocatePerpendicular(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B,
                                       const std::array<bool, 3>& rod_axes) {
  AllocationResult out;
  out.near_singular = !(B.squaredNorm() > 0.0);
  Eigen::Vector3d m = MagneticOnlyDipole_B_Am2(T_c, B);
  for (int i = 0; i < 3; ++i) {
    if (!rod_axes[static_cast<std::size_t>(i)]) m[i] = 0.0;
  }
  out.m_B_Am2 = m;
  return out;
}

}  // namespace magsim
