// Truth sources: an independent brute-force evaluation (exact Newtonian torque on a cloud of point
// masses with the same inertia); the textbook pitch-only closed form T_y = 3 n² (I_z − I_x) sθ cθ;
// the invariant "no torque when the local vertical is a principal axis".
#include "dynamics/disturbances/gravity_gradient.hpp"

#include <array>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/attitude.hpp"
#include "core/constants.hpp"

namespace magsim {
namespace {

constexpr double kRadius_m = 6878137.0;  // 500 km altitude

struct PointMass {
  double mass_kg;
  Eigen::Vector3d rho_B_m;  // position relative to the centre of mass, body axes
};

// Six masses at ±1 m on each body axis (pairs keep the centre of mass at 0) reproduce diagonal
// inertia (I_x, I_y, I_z): with s_k = 2 m_k d_k², I_x = s_y + s_z etc.
std::array<PointMass, 6> CloudFor(const Eigen::Vector3d& principal_kgm2) {
  const double sx = 0.5 * (principal_kgm2.y() + principal_kgm2.z() - principal_kgm2.x());
  const double sy = 0.5 * (principal_kgm2.x() + principal_kgm2.z() - principal_kgm2.y());
  const double sz = 0.5 * (principal_kgm2.x() + principal_kgm2.y() - principal_kgm2.z());
  return {{{sx / 2, Eigen::Vector3d(1, 0, 0)}, {sx / 2, Eigen::Vector3d(-1, 0, 0)},
           {sy / 2, Eigen::Vector3d(0, 1, 0)}, {sy / 2, Eigen::Vector3d(0, -1, 0)},
           {sz / 2, Eigen::Vector3d(0, 0, 1)}, {sz / 2, Eigen::Vector3d(0, 0, -1)}}};
}

// Exact Newtonian torque Σ ρ_i × F_i, F_i = −μ m_i (r + ρ_i) / |r + ρ_i|³, in long double: the
// individual torques (~60 N·m) cancel down to ~1e-5 N·m, a factor ~1e7 that would eat half of the
// double mantissa; x87 long double (64-bit mantissa) keeps ~1e-12 relative.
Eigen::Vector3d BruteForceTorque_B_Nm(const std::array<PointMass, 6>& cloud, const Eigen::Vector3d& r_B_m) {
  long double T[3] = {0.0L, 0.0L, 0.0L};
  for (const PointMass& p : cloud) {
    const long double rho[3] = {p.rho_B_m.x(), p.rho_B_m.y(), p.rho_B_m.z()};
    const long double d[3] = {r_B_m.x() + rho[0], r_B_m.y() + rho[1], r_B_m.z() + rho[2]};
    const long double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const long double k = -static_cast<long double>(kEarthMu_m3_s2) * p.mass_kg / (dn * dn * dn);
    const long double F[3] = {k * d[0], k * d[1], k * d[2]};
    T[0] += rho[1] * F[2] - rho[2] * F[1];
    T[1] += rho[2] * F[0] - rho[0] * F[2];
    T[2] += rho[0] * F[1] - rho[1] * F[0];
  }
  return {static_cast<double>(T[0]), static_cast<double>(T[1]), static_cast<double>(T[2])};
}

TEST(dynamics_gravity_gradient, MatchesPointMassSum) {
  // The formula is first order in ρ/r; the symmetric cloud cancels the next (odd) order, leaving
  // ~(ρ/r)² ≈ 2e-14 relative. With the brute force's ~1e-12 round-off, 1e-9 relative is safe.
  constexpr double kTolRelative = 1e-9;
  const Eigen::Vector3d principal(30.0, 40.0, 20.0);
  const auto cloud = CloudFor(principal);
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const PointMass& p : cloud) {
    inertia += p.mass_kg * (p.rho_B_m.squaredNorm() * Eigen::Matrix3d::Identity() - p.rho_B_m * p.rho_B_m.transpose());
  }
  ASSERT_LT((inertia - Eigen::Matrix3d(principal.asDiagonal())).norm(), 1e-12);

  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d r_B_m = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized() * kRadius_m;
    const Eigen::Vector3d brute_B_Nm = BruteForceTorque_B_Nm(cloud, r_B_m);
    const Eigen::Vector3d T_B_Nm = GravityGradientTorque_B_Nm(inertia, r_B_m);
    ASSERT_LT((T_B_Nm - brute_B_Nm).norm(), kTolRelative * brute_B_Nm.norm()) << "trial " << trial;
    // Zenith and nadir give the same torque.
    ASSERT_LT((GravityGradientTorque_B_Nm(inertia, -r_B_m) - T_B_Nm).norm(), 1e-15 * T_B_Nm.norm() + 1e-25);
  }
}

TEST(dynamics_gravity_gradient, PitchOnlyClosedForm) {
  const Eigen::Matrix3d inertia = Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal();
  const double n2 = kEarthMu_m3_s2 / std::pow(kRadius_m, 3);
  const double pitch_rad = 10.0 * kDegToRad;
  // Zenith in O is −z_O; in B it is R_BO (0, 0, −1).
  const Eigen::Vector3d r_B_m = R_BO_Nonlinear({0.0, pitch_rad, 0.0}) * Eigen::Vector3d(0, 0, -kRadius_m);
  const Eigen::Vector3d T_B_Nm = GravityGradientTorque_B_Nm(inertia, r_B_m);
  const double expected_Nm = 3.0 * n2 * (20.0 - 30.0) * std::sin(pitch_rad) * std::cos(pitch_rad);
  EXPECT_NEAR(T_B_Nm.y(), expected_Nm, 1e-15 * std::fabs(expected_Nm) * 10);
  EXPECT_NEAR(T_B_Nm.x(), 0.0, 1e-20);
  EXPECT_NEAR(T_B_Nm.z(), 0.0, 1e-20);
  // Restoring sign for I_x > I_z: positive pitch gives negative pitch torque.
  EXPECT_LT(T_B_Nm.y(), 0.0);
}

TEST(dynamics_gravity_gradient, ZeroWhenVerticalIsPrincipal) {
  const Eigen::Matrix3d inertia = Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal();
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(GravityGradientTorque_B_Nm(inertia, Eigen::Vector3d::Unit(axis) * kRadius_m).norm(), 0.0);
  }
}

}  // namespace
}  // namespace magsim
