// Pins the quaternion convention of core/quaternion.hpp.
// Truth sources: hand-computed rotations of basis vectors; the passive R3 of docs/conventions.md;
// a central finite difference of the exact constant-rate attitude q(t) = q0 ⊗ exp(½ w t).
#include "core/quaternion.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/elementary_rotations.hpp"
#include "core/constants.hpp"

namespace magsim {
namespace {

// A few ulp of O(1) quantities built from sin/cos.
constexpr double kTolRoundoff = 1e-15;

TEST(dynamics_quaternion, ScalarFirstOrderAndEigenStorageOrder) {
  const Eigen::Quaterniond q(0.5, -0.5, 0.5, 0.5);  // Eigen constructor: (w, x, y, z)
  const QuaternionWxyz wxyz = ToScalarFirst(q);
  EXPECT_EQ(wxyz[0], 0.5);
  EXPECT_EQ(wxyz[1], -0.5);
  EXPECT_EQ(wxyz[2], 0.5);
  EXPECT_EQ(wxyz[3], 0.5);
  // The one place coeffs() is read by index: to document that Eigen stores (x, y, z, w).
  EXPECT_EQ(q.coeffs()[0], -0.5);
  EXPECT_EQ(q.coeffs()[3], 0.5);
  const Eigen::Quaterniond back = FromScalarFirst(wxyz);
  EXPECT_EQ(back.w(), q.w());
  EXPECT_EQ(back.x(), q.x());
  EXPECT_EQ(back.y(), q.y());
  EXPECT_EQ(back.z(), q.z());
}

TEST(dynamics_quaternion, QAbMapsBCoordinatesToACoordinates) {
  // B = A turned +90° about z_A. Then x_B = y_A, so v_B = (1,0,0) must become v_A = (0,1,0).
  const Eigen::Quaterniond q_AB(Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitZ()));
  EXPECT_LT((q_AB * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), kTolRoundoff);
  EXPECT_LT((q_AB.toRotationMatrix() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), kTolRoundoff);
  // The passive R3(a) is R_BA for that same B, hence q_AB.toRotationMatrix() = R3(a)ᵀ.
  EXPECT_LT((q_AB.toRotationMatrix() - R3(kPi / 2.0).transpose()).norm(), kTolRoundoff);
}

TEST(dynamics_quaternion, DerivativeMatchesFiniteDifferenceOfConstantRateMotion) {
  // With constant body rate w, R_IB(t) = R_IB(0) exp([w×] t), i.e. q(t) = q0 ⊗ AngleAxis(|w| t, ŵ).
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(0.3, -0.2, 0.9, 0.1).normalized();
  const Eigen::Vector3d w_BI_B(0.05, -0.02, 0.08);
  const auto q_at = [&](double t) {
    return ToScalarFirst(q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w_BI_B.norm() * t, w_BI_B.normalized())));
  };
  // Central difference: truncation h² |q'''| / 6 with |q'''| ≈ (|w|/2)³ ≈ 1e-4, i.e. 2e-11 at
  // h = 1e-3 s; round-off eps / h ≈ 2e-13.
  constexpr double kStep_s = 1e-3;
  constexpr double kTolFiniteDifference = 1e-10;
  const QuaternionWxyz plus = q_at(kStep_s), minus = q_at(-kStep_s);
  const QuaternionWxyz rate = QuaternionDerivative_IB(ToScalarFirst(q0), w_BI_B);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(rate[static_cast<std::size_t>(k)],
                (plus[static_cast<std::size_t>(k)] - minus[static_cast<std::size_t>(k)]) / (2.0 * kStep_s),
                kTolFiniteDifference)
        << "component " << k << " (w, x, y, z)";
  }
}

}  // namespace
}  // namespace magsim
