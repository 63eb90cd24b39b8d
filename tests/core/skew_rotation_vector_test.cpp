// The cross-product matrix and the rotation-vector maps of core/skew.hpp and core/rotation_vector.hpp.
// Truth values: the definition a × b (Eigen's cross), Eigen's AngleAxis (an independent
// implementation of the same exponential map), and the round trip log(exp(φ)) = φ for |φ| < π.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/rotation_vector.hpp"
#include "core/skew.hpp"

namespace magsim {
namespace {

// A few ulp of O(1) quantities.
constexpr double kTolRoundoff = 1e-15;

TEST(core_skew, TimesAVectorIsTheCrossProductAndItIsAntisymmetric) {
  const Eigen::Vector3d a(0.3, -1.2, 2.5), b(-0.7, 0.4, 1.1);
  EXPECT_LT((Skew(a) * b - a.cross(b)).norm(), kTolRoundoff);
  EXPECT_EQ(Skew(a).transpose(), -Skew(a));
  EXPECT_EQ(Skew(a) * a, Eigen::Vector3d::Zero());
}

TEST(core_rotation_vector, ExponentialMapMatchesEigenAngleAxisAcrossTheSeriesThreshold) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  // Angles below, at and above kRotationVectorSeriesAngle_rad, up to π.
  for (const double angle : {0.0, 1e-9, 1e-5, 9.99e-3, 1e-2, 1.01e-2, 0.3, 2.0, kPi}) {
    const Eigen::Quaterniond q = QuaternionFromRotationVector(angle * axis);
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(angle, axis));
    EXPECT_NEAR(q.w(), expected.w(), kTolRoundoff) << angle;
    EXPECT_LT((q.vec() - expected.vec()).norm(), kTolRoundoff) << angle;
    EXPECT_NEAR(q.norm(), 1.0, kTolRoundoff) << angle;
  }
}

TEST(core_rotation_vector, LogarithmInvertsTheExponentialAndIgnoresTheSignOfQ) {
  const Eigen::Vector3d axis = Eigen::Vector3d(-0.2, 0.9, 0.4).normalized();
  for (const double angle : {0.0, 1e-12, 1e-6, 9.99e-3, 1e-2, 1.01e-2, 0.5, 3.0, kPi - 1e-6}) {
    const Eigen::Vector3d phi = angle * axis;
    const Eigen::Quaterniond q = QuaternionFromRotationVector(phi);
    const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    // Relative round-off of the angle (a few ulp; atan2 keeps it near π too), and exact at 0.
    const double tol = 2e-15 * angle;
    EXPECT_LE((RotationVectorFromQuaternion(q) - phi).norm(), tol) << angle;
    EXPECT_LE((RotationVectorFromQuaternion(minus_q) - phi).norm(), tol) << angle;
  }
}

TEST(core_rotation_vector, ConstantRateIncrementComposesAsTheBodyRotation) {
  // q_IB(t + Δt) = q_IB(t) ⊗ exp(w Δt / 2) for a constant body rate: the same as composing with
  // Eigen's AngleAxis about the body axis (core/quaternion.hpp's constant-rate solution).
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(0.3, -0.2, 0.9, 0.1).normalized();
  const Eigen::Vector3d w_BI_B(0.05, -0.02, 0.08);
  const double dt = 7.0;
  const Eigen::Quaterniond a = q0 * QuaternionFromRotationVector(w_BI_B * dt);
  const Eigen::Quaterniond b = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w_BI_B.norm() * dt, w_BI_B.normalized()));
  EXPECT_LT(a.angularDistance(b), 1e-14);
}

}  // namespace
}  // namespace magsim
