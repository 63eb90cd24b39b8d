// Truth sources: orthonormality (invariant); basis-vector images computed by hand from the passive
// R1, R2, R3 of docs/conventions.md; Euler → R → Euler round trip (inverse); Taylor's theorem for the
// linearised matrix (error ratio 4 when the angle halves); paper Eqs. 21-22 as printed.
#include "core/attitude.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/constants.hpp"

namespace magsim {
namespace {

// Products of three rotation matrices of sin/cos values: a few ulp of O(1) entries.
constexpr double kTolRotation = 1e-14;
constexpr int kRandomTrials = 10000;

EulerAngles321 Deg(double roll_deg, double pitch_deg, double yaw_deg) {
  return {roll_deg * kDegToRad, pitch_deg * kDegToRad, yaw_deg * kDegToRad};
}

void ExpectVectorNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_LT((actual - expected).norm(), tol) << "actual " << actual.transpose() << " expected " << expected.transpose();
}

TEST(dynamics_attitude, RotationIsOrthonormalWithDeterminantOne) {
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> angle(-kPi, kPi), pitch(-kPi / 2.0, kPi / 2.0);
  for (int i = 0; i < kRandomTrials; ++i) {
    const Eigen::Matrix3d R = R_BO_Nonlinear({angle(rng), pitch(rng), angle(rng)});
    ASSERT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), kTolRotation);
    ASSERT_NEAR(R.determinant(), 1.0, kTolRotation);
  }
}

// Hand computation from R3(90°) = [[0,1,0],[−1,0,0],[0,0,1]]: positive yaw turns x_B toward y_O, so
// x_O seen in B is −y_B and y_O is +x_B.
TEST(dynamics_attitude, YawOnlyConvention) {
  const Eigen::Matrix3d R_BO = R_BO_Nonlinear(Deg(0, 0, 90));
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), kTolRotation);
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(), kTolRotation);
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), kTolRotation);
}

// R2(90°) = [[0,0,−1],[0,1,0],[1,0,0]]: x_O → +z_B, z_O → −x_B.
TEST(dynamics_attitude, PitchOnlyConvention) {
  const Eigen::Matrix3d R_BO = R_BO_Nonlinear(Deg(0, 90, 0));
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), kTolRotation);
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX(), kTolRotation);
}

// R1(90°) = [[1,0,0],[0,0,1],[0,−1,0]]: y_O → −z_B, z_O → +y_B.
TEST(dynamics_attitude, RollOnlyConvention) {
  const Eigen::Matrix3d R_BO = R_BO_Nonlinear(Deg(90, 0, 0));
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(), kTolRotation);
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), kTolRotation);
}

// Order of the sequence (yaw first, then pitch): R2(90°) R3(90°) sends x_O → R2·(0,−1,0) = −y_B,
// y_O → R2·(1,0,0) = +z_B, z_O → R2·(0,0,1) = −x_B. The opposite order R3 R2 would send x_O → +z_B.
TEST(dynamics_attitude, YawThenPitchOrder) {
  const Eigen::Matrix3d R_BO = R_BO_Nonlinear(Deg(0, 90, 90));
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), kTolRotation);
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), kTolRotation);
  ExpectVectorNear(R_BO * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX(), kTolRotation);
}

TEST(dynamics_attitude, EulerRoundTrip) {
  // Away from gimbal lock (|θ| ≤ 1.5 rad, cos θ ≥ 0.07) roll and yaw are recovered to
  // ~eps / cos θ ≈ 3e-15; 1e-12 leaves margin for the atan2/asin conditioning.
  constexpr double kTolAngle_rad = 1e-12;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi + 1e-9, kPi), pitch(-1.5, 1.5);
  for (int i = 0; i < kRandomTrials; ++i) {
    const EulerAngles321 a{angle(rng), pitch(rng), angle(rng)};
    const EulerAngles321 b = Euler321From_R_BO(R_BO_Nonlinear(a));
    ASSERT_NEAR(b.roll_rad, a.roll_rad, kTolAngle_rad);
    ASSERT_NEAR(b.pitch_rad, a.pitch_rad, kTolAngle_rad);
    ASSERT_NEAR(b.yaw_rad, a.yaw_rad, kTolAngle_rad);
  }
}

TEST(dynamics_attitude, GimbalLockReturnsAnEquivalentRotation) {
  for (const double pitch_deg : {90.0, -90.0}) {
    const Eigen::Matrix3d R = R_BO_Nonlinear(Deg(20, pitch_deg, 35));
    const EulerAngles321 b = Euler321From_R_BO(R);
    EXPECT_EQ(b.yaw_rad, 0.0);
    EXPECT_LT((R_BO_Nonlinear(b) - R).norm(), 1e-7);  // pitch from asin near ±1 is only √eps accurate
  }
}

TEST(dynamics_attitude, PitchArgumentIsClamped) {
  Eigen::Matrix3d R = R_BO_Nonlinear(Deg(0, 90, 0));
  R(0, 2) = -1.0 - 4.0 * std::numeric_limits<double>::epsilon();  // round-off just outside asin's domain
  const EulerAngles321 b = Euler321From_R_BO(R);
  EXPECT_TRUE(std::isfinite(b.pitch_rad));
  EXPECT_NEAR(b.pitch_rad, kPi / 2.0, 1e-15);
}

TEST(dynamics_attitude, LinearizedIsFirstOrderAccurate) {
  // Taylor: R_nonlinear − R_linearized = O(α²), so halving α divides the error by ≈ 4. The O(α³)
  // remainder shifts the ratio by O(α) relative; at α = 0.02 rad a band of ±2 % is ample.
  for (const EulerAngles321 direction : {EulerAngles321{1, 1, 1}, EulerAngles321{1, 0, 0}, EulerAngles321{0.3, -0.7, 0.5}}) {
    const auto error = [&](double alpha) {
      const EulerAngles321 a{alpha * direction.roll_rad, alpha * direction.pitch_rad, alpha * direction.yaw_rad};
      return (R_BO_Nonlinear(a) - R_BO_Linearized(a)).norm();
    };
    constexpr double kAlpha_rad = 0.02;
    EXPECT_NEAR(error(kAlpha_rad) / error(kAlpha_rad / 2.0), 4.0, 0.08);
  }
  EXPECT_EQ((R_BO_Linearized({0, 0, 0}) - Eigen::Matrix3d::Identity()).norm(), 0.0);
}

TEST(dynamics_attitude, PaperPrintedFormsAreTransposes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < kRandomTrials; ++i) {
    const EulerAngles321 a{angle(rng), angle(rng), angle(rng)};
    ASSERT_LT((R_BO_PaperPrintedNonlinear(a) - R_BO_Nonlinear(a).transpose()).norm(), kTolRotation);
    ASSERT_EQ((R_BO_PaperPrintedLinearized(a) - R_BO_Linearized(a).transpose()).norm(), 0.0);
  }
}

}  // namespace
}  // namespace magsim
