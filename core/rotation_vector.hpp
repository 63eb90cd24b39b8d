#pragma once
/// Rotation vectors (angle · unit axis) and unit quaternions, in the convention of core/quaternion.hpp:
///   QuaternionFromRotationVector(φ) = (cos(|φ|/2), sin(|φ|/2) φ/|φ|)   (the exponential map),
///   RotationVectorFromQuaternion(q) = its inverse, with q and −q giving the same vector of angle ≤ π.
/// Used for small attitude errors and increments: q_AB ⊗ QuaternionFromRotationVector(φ_B) turns B
/// by |φ| about φ (axis in B coordinates); the body-rate increment over Δt at constant w_BI_B is
/// φ = w_BI_B Δt, exactly (Markley & Crassidis 2014, §2.7, the quaternion kinematics at constant rate).
/// Near |φ| = 0 the ratios sin(x)/x are taken from their Taylor series so that no 0/0 occurs and the
/// relative error stays at round-off. Never throws, no allocation, finite for finite input.
#include <cmath>

#include <Eigen/Geometry>

namespace magsim {

/// Below this angle the series of sin(x/2)/x and x/sin(x/2) are used: their first neglected terms are
/// x⁶/322560 and ≈ x⁶/31200 relative, 3e-18 and 3e-17 at x = 1e-2 rad, under double round-off.
inline constexpr double kRotationVectorSeriesAngle_rad = 1e-2;

inline Eigen::Quaterniond QuaternionFromRotationVector(const Eigen::Vector3d& phi_rad) {
  const double x = phi_rad.norm();
  const double x2 = x * x;
  // s = sin(x/2)/x: series 1/2 − x²/48 + x⁴/3840.
  const double s = x < kRotationVectorSeriesAngle_rad ? 0.5 - x2 / 48.0 + x2 * x2 / 3840.0 : std::sin(0.5 * x) / x;
  return Eigen::Quaterniond(std::cos(0.5 * x), s * phi_rad.x(), s * phi_rad.y(), s * phi_rad.z());
}

/// The rotation vector of angle in [0, π] of a unit quaternion (the sign of q is chosen with w ≥ 0).
/// Precondition: |q| = 1 to round-off (a non-unit q is normalised first).
inline Eigen::Vector3d RotationVectorFromQuaternion(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q = Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());  // same rotation, the short way round
  const Eigen::Vector3d v = q.vec();
  const double sin_half = v.norm();
  // atan2 keeps full precision at both ends (asin loses it near π, acos near 0).
  const double half = std::atan2(sin_half, q.w());
  // x / sin(x/2) with x = 2·half: series 2 + x²/12 + 7x⁴/2880 near 0.
  const double x = 2.0 * half;
  const double x2 = x * x;
  const double scale = x < kRotationVectorSeriesAngle_rad ? 2.0 + x2 / 12.0 + 7.0 * x2 * x2 / 2880.0 : x / sin_half;
  return scale * v;
}

}  // namespace magsim
