// Truth sources: hand-computed Eq. 24 case; invariants over 10⁴ random fields and commands with a
// fixed seed: (m × B)·B = 0, A u reproduces T_c when the model field is the true field (paper
// Section 4.5 / docs/conventions.md "Check"), saturation limits never exceeded and direction kept.
#include "control/allocation/allocation.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "dynamics/actuators.hpp"

namespace magsim {
namespace {

constexpr int kTrials = 10000;
constexpr double kEps64 = std::numeric_limits<double>::epsilon();

struct RandomCase {
  Eigen::Vector3d B_B_T;
  Eigen::Vector3d T_c_B_Nm;
};

// Field: uniform random direction, 20-60 µT (LEO range). Torque: components up to 1e-3 N·m.
class CaseGenerator {
 public:
  explicit CaseGenerator(unsigned seed) : rng_(seed) {}
  RandomCase Next() {
    const Eigen::Vector3d direction = Eigen::Vector3d(normal_(rng_), normal_(rng_), normal_(rng_)).normalized();
    const Eigen::Vector3d T(torque_(rng_), torque_(rng_), torque_(rng_));
    return {direction * field_(rng_), T};
  }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> normal_;
  std::uniform_real_distribution<double> field_{20e-6, 60e-6};
  std::uniform_real_distribution<double> torque_{-1e-3, 1e-3};
};

TEST(control_allocation, Eq24HandComputedCase) {
  // B = (1e-5, 2e-5, -1e-5) T, T_c = (1e-4, 2e-4, 3e-4) N·m:
  // m_x = T_z / B_y = 15, m_z = −T_x / B_y = −5, τ_w = T_y + (B_x T_x + B_z T_z)/B_y = 2e-4 − 1e-4 = 1e-4.
  const AllocationResult r = AllocateEq24({1e-4, 2e-4, 3e-4}, {1e-5, 2e-5, -1e-5});
  EXPECT_NEAR(r.m_B_Am2.x(), 15.0, 1e-13);
  EXPECT_EQ(r.m_B_Am2.y(), 0.0);
  EXPECT_NEAR(r.m_B_Am2.z(), -5.0, 1e-13);
  EXPECT_NEAR(r.tau_wheel_Nm, 1e-4, 1e-18);
  EXPECT_FALSE(r.near_singular);
}

TEST(control_allocation, RodTorqueIsOrthogonalToField) {
  // Cross-product identity (m × B)·B = 0: the rods can never produce torque along B; the wheel must.
  // Round-off: |(m × B)·B| ≲ 4 eps |m| |B|².
  CaseGenerator gen(1);
  for (int i = 0; i < kTrials; ++i) {
    const RandomCase c = gen.Next();
    const AllocationResult r = AllocateEq24(c.T_c_B_Nm, c.B_B_T);
    const double along = r.m_B_Am2.cross(c.B_B_T).dot(c.B_B_T);
    ASSERT_LE(std::fabs(along), 4.0 * kEps64 * r.m_B_Am2.norm() * c.B_B_T.squaredNorm()) << "trial " << i;
  }
}

TEST(control_allocation, Eq24ReproducesCommandWhenModelIsTruth) {
  // Eq. 24 is the exact inverse of A. In floating point the y component cancels terms of size
  // |T| |B| / |B_y|, so the error bound is c·eps·|T|·|B|/|B_y|; c = 16 covers the ~6 roundings.
  // For |B_y| ≥ 0.1 |B| this is ≤ 4e-14 relative, well inside the brief's 1e-12.
  constexpr double kRoundingsFactor = 16.0;
  CaseGenerator gen(2);
  int near_singular = 0;
  for (int i = 0; i < kTrials; ++i) {
    const RandomCase c = gen.Next();
    const AllocationResult r = AllocateEq24(c.T_c_B_Nm, c.B_B_T);
    const double by_fraction = std::fabs(c.B_B_T.y()) / c.B_B_T.norm();
    ASSERT_EQ(r.near_singular, by_fraction < 1e-3) << "trial " << i;
    if (r.near_singular) {
      ++near_singular;
      continue;  // the torque is deliberately not reproduced there
    }
    const ActuatorOutput out = ApplyActuators(r.m_B_Am2, r.tau_wheel_Nm, 0.0, c.B_B_T, ActuatorLimits{});
    const double error = (out.tau_B_Nm - c.T_c_B_Nm).norm();
    ASSERT_LE(error, kRoundingsFactor * kEps64 * c.T_c_B_Nm.norm() / by_fraction) << "trial " << i;
    if (by_fraction >= 0.1) {
      ASSERT_LE(error, 1e-12 * c.T_c_B_Nm.norm());
    }
  }
  EXPECT_LT(near_singular, kTrials / 100);  // ≈ 1e-3 of uniform directions
}

TEST(control_allocation, LeastSquaresReproducesCommandWhenByIsNotSmall) {
  // With λ = 1e-14 |B|² the regularisation bias is ~λ/B_y² ≤ 1e-12 relative for |B_y| ≥ 0.1 |B|;
  // the normalised 3×3 LDLT adds ~eps·cond ≈ 1e-14. Tolerance 1e-11 relative.
  constexpr double kTinyRegularization = 1e-14;
  constexpr double kTolRelative = 1e-11;
  CaseGenerator gen(3);
  int checked = 0;
  for (int i = 0; i < kTrials; ++i) {
    const RandomCase c = gen.Next();
    if (std::fabs(c.B_B_T.y()) < 0.1 * c.B_B_T.norm()) continue;
    ++checked;
    const AllocationResult r = AllocateLeastSquares(c.T_c_B_Nm, c.B_B_T, kTinyRegularization);
    ASSERT_FALSE(r.near_singular);
    const ActuatorOutput out = ApplyActuators(r.m_B_Am2, r.tau_wheel_Nm, 0.0, c.B_B_T, ActuatorLimits{});
    ASSERT_LE((out.tau_B_Nm - c.T_c_B_Nm).norm(), kTolRelative * c.T_c_B_Nm.norm()) << "trial " << i;
    // And it is the same solution as Eq. 24 (A is invertible there).
    const AllocationResult eq24 = AllocateEq24(c.T_c_B_Nm, c.B_B_T);
    ASSERT_LE((r.m_B_Am2 - eq24.m_B_Am2).norm(), kTolRelative * eq24.m_B_Am2.norm() * 10.0) << "trial " << i;
  }
  EXPECT_GT(checked, kTrials * 8 / 10);
}

TEST(control_allocation, LeastSquaresStaysBoundedNearSingularity) {
  // Default regularisation 1e-6: at B_y = 1e-9 |B| Eq. 24 (without its guard) would need |m| ~ 1e9×
  // larger than normal; the damped solution keeps |m| ≲ |T| / (|B| √λ') with λ' = 1e-6.
  const Eigen::Vector3d B(3e-5, 3e-14, -2e-5);
  const Eigen::Vector3d T(1e-4, 2e-4, -1e-4);
  const AllocationResult r = AllocateLeastSquares(T, B);
  EXPECT_TRUE(r.near_singular);
  EXPECT_TRUE(r.m_B_Am2.allFinite());
  EXPECT_LT(r.m_B_Am2.norm(), T.norm() / (B.norm() * std::sqrt(1e-6)));
  // The achievable part (along y via the wheel) is still delivered: with B_y ≈ 0 the rods make only
  // y torque (−B_z m_x + B_x m_z), and the wheel, unpenalised, completes T_y.
  const ActuatorOutput out = ApplyActuators(r.m_B_Am2, r.tau_wheel_Nm, 0.0, B, ActuatorLimits{});
  EXPECT_NEAR(out.tau_B_Nm.y(), T.y(), 1e-12 * T.norm());
}

TEST(control_allocation, SingularFieldsGiveFiniteOutputs) {
  const Eigen::Vector3d T(1e-4, 2e-4, -1e-4);
  for (const Eigen::Vector3d& B : {Eigen::Vector3d(3e-5, 0.0, -2e-5), Eigen::Vector3d(3e-5, -0.0, -2e-5),
                                   Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(-1e-5, -1e-12, 4e-5)}) {
    for (const AllocationResult& r : {AllocateEq24(T, B), AllocateLeastSquares(T, B)}) {
      EXPECT_TRUE(r.m_B_Am2.allFinite()) << B.transpose();
      EXPECT_TRUE(std::isfinite(r.tau_wheel_Nm)) << B.transpose();
      EXPECT_TRUE(r.near_singular) << B.transpose();
      EXPECT_EQ(r.m_B_Am2.y(), 0.0);
    }
  }
  // B = 0: Eq. 24 returns zeros; least squares still uses the wheel for T_y.
  const AllocationResult zero_eq24 = AllocateEq24(T, Eigen::Vector3d::Zero());
  EXPECT_EQ(zero_eq24.m_B_Am2, Eigen::Vector3d::Zero());
  EXPECT_EQ(zero_eq24.tau_wheel_Nm, 0.0);
  const AllocationResult zero_ls = AllocateLeastSquares(T, Eigen::Vector3d::Zero());
  EXPECT_EQ(zero_ls.m_B_Am2, Eigen::Vector3d::Zero());
  EXPECT_EQ(zero_ls.tau_wheel_Nm, T.y());
  // The guard replaces B_y by ±1e-3 |B| with the sign of B_y (+ for ±0): m_x = T_z / B_y'.
  const Eigen::Vector3d B(3e-5, 0.0, -2e-5);
  EXPECT_NEAR(AllocateEq24(T, B).m_B_Am2.x(), T.z() / (1e-3 * B.norm()), 1e-9);
  EXPECT_NEAR(AllocateEq24(T, Eigen::Vector3d(3e-5, -0.0, -2e-5)).m_B_Am2.x(), T.z() / (1e-3 * B.norm()), 1e-9);
  const Eigen::Vector3d B_negative(3e-5, -1e-12, -2e-5);
  EXPECT_NEAR(AllocateEq24(T, B_negative).m_B_Am2.x(), -T.z() / (1e-3 * B_negative.norm()), 1e-9);
}

TEST(control_allocation, SaturatedAllocationNeverExceedsLimitsAndKeepsDirection) {
  ActuatorLimits limits;
  limits.max_rod_dipole_Am2 = {10.0, 10.0, 10.0};
  limits.max_wheel_torque_Nm = 5e-4;
  limits.max_wheel_momentum_Nms = 0.5;
  CaseGenerator gen(4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> momentum(-0.6, 0.6);
  int rod_saturated = 0;
  for (int i = 0; i < kTrials; ++i) {
    const RandomCase c = gen.Next();
    const AllocationResult r = AllocateEq24(c.T_c_B_Nm, c.B_B_T);
    const ActuatorOutput out = ApplyActuators(r.m_B_Am2, r.tau_wheel_Nm, momentum(rng), c.B_B_T, limits);
    const double cap = limits.max_rod_dipole_Am2[0] * (1.0 + 4.0 * kEps64);  // one rounding of the scale
    ASSERT_LE(std::fabs(out.m_B_Am2.x()), cap);
    ASSERT_LE(std::fabs(out.m_B_Am2.z()), cap);
    ASSERT_LE(std::fabs(out.tau_wheel_Nm), limits.max_wheel_torque_Nm);
    // Direction of (m_x, m_z) unchanged: parallel and same orientation.
    const double cross = r.m_B_Am2.x() * out.m_B_Am2.z() - r.m_B_Am2.z() * out.m_B_Am2.x();
    ASSERT_LE(std::fabs(cross), 1e-12 * r.m_B_Am2.norm() * out.m_B_Am2.norm() + 1e-300);
    ASSERT_GE(r.m_B_Am2.dot(out.m_B_Am2), 0.0);
    rod_saturated += out.rod_saturated ? 1 : 0;
  }
  EXPECT_GT(rod_saturated, kTrials / 10);  // the limits were actually exercised
}

// Cross-product law (truth: the vector identity (B × T) × B = T|B|² − B(B·T)): with three rods the
// rods' torque m × B is the part of T_c perpendicular to B, and the wheel closes the y component.
TEST(control_allocation, CrossProductGivesThePerpendicularTorque) {
  CaseGenerator gen(11);
  for (int i = 0; i < kTrials; ++i) {
    const RandomCase c = gen.Next();
    const AllocationResult r = AllocateCrossProduct(c.T_c_B_Nm, c.B_B_T);
    const Eigen::Vector3d b = c.B_B_T.normalized();
    const Eigen::Vector3d T_perp = c.T_c_B_Nm - c.T_c_B_Nm.dot(b) * b;
    const Eigen::Vector3d T_rods = r.m_B_Am2.cross(c.B_B_T);
    ASSERT_LT((T_rods - T_perp).norm(), 1e-12 * c.T_c_B_Nm.norm());
    ASSERT_NEAR(r.m_B_Am2.dot(c.B_B_T), 0.0, 1e-12 * r.m_B_Am2.norm() * c.B_B_T.norm());  // m ⟂ B
    ASSERT_NEAR(T_rods.y() + r.tau_wheel_Nm, c.T_c_B_Nm.y(), 1e-12 * c.T_c_B_Nm.norm());
    ASSERT_FALSE(r.near_singular);
  }
  // Without a y rod the y dipole is zero; no field gives no dipole and the wheel keeps T_c,y.
  const Eigen::Vector3d T(1e-3, 2e-3, -1e-3), B(2e-5, 1e-5, -3e-5);
  EXPECT_EQ(AllocateCrossProduct(T, B, {true, false, true}).m_B_Am2.y(), 0.0);
  const AllocationResult none = AllocateCrossProduct(T, Eigen::Vector3d::Zero());
  EXPECT_TRUE(none.near_singular);
  EXPECT_EQ(none.m_B_Am2, Eigen::Vector3d::Zero());
  EXPECT_EQ(none.tau_wheel_Nm, T.y());
}

}  // namespace
}  // namespace magsim
