// TRIAD of estimation/triad.hpp. Truth values: exact vector pairs made from a known rotation (TRIAD
// must return it); the construction's property that the first vector is matched exactly; the
// covariance's closed form for orthogonal vectors (σ2² about b1, σ1² across it, by hand from the
// formula of Shuster & Oh 1981) and a Monte Carlo sample covariance of TRIAD's own error (an
// independent estimate of the first-order covariance).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "core/constants.hpp"
#include "core/rotation_vector.hpp"
#include "estimation/triad.hpp"
#include "estimation_test_support.hpp"

namespace magsim {
namespace {

TEST(estimation_triad, ExactVectorsGiveTheRotationBack) {
  RandomStream rng(11, "triad");
  for (int k = 0; k < 200; ++k) {
    const Eigen::Quaterniond q_IB = test::RandomRotation(rng);
    const Eigen::Vector3d r1 = test::RandomUnitVector(rng), r2 = test::RandomUnitVector(rng);
    const VectorObservation o1{q_IB.conjugate() * r1, r1, 1e-3}, o2{q_IB.conjugate() * r2, r2, 1e-2};
    const AttitudeSolution s = Triad(o1, o2);
    ASSERT_TRUE(s.valid);
    // Round-off of two 3×3 triads and a matrix→quaternion conversion; random pairs as close as a few
    // degrees lose a little more through 1/|r1 × r2|.
    EXPECT_LT(s.q_IB.angularDistance(q_IB), 1e-13) << k;
    EXPECT_LT(s.residual_chi2, 1e-18);
  }
}

TEST(estimation_triad, TheFirstVectorIsMatchedExactly) {
  RandomStream rng(12, "triad");
  const Eigen::Quaterniond q_IB = test::RandomRotation(rng);
  const Eigen::Vector3d r1 = Eigen::Vector3d(1, 2, 3).normalized(), r2 = Eigen::Vector3d(-1, 0.5, 0.2).normalized();
  const Eigen::Vector3d b1 = test::NoisyUnitVector(q_IB.conjugate() * r1, 1e-3, rng);
  const Eigen::Vector3d b2 = test::NoisyUnitVector(q_IB.conjugate() * r2, 1e-2, rng);
  const AttitudeSolution s = Triad({b1, r1, 1e-3}, {b2, r2, 1e-2});
  ASSERT_TRUE(s.valid);
  EXPECT_LT((s.q_IB.conjugate() * r1 - b1).norm(), 1e-15);
  // The second is matched only in the plane: R_BI r2 lies in span(b1, b2).
  EXPECT_LT(std::abs((s.q_IB.conjugate() * r2).dot(b1.cross(b2).normalized())), 1e-15);
}

TEST(estimation_triad, ParallelOrZeroVectorsAreReportedNeverNaN) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  const std::array<std::array<VectorObservation, 2>, 5> cases{{
      {VectorObservation{x, x, 1e-3}, VectorObservation{x, y, 1e-3}},        // body pair parallel
      {VectorObservation{x, x, 1e-3}, VectorObservation{-x, y, 1e-3}},       // antiparallel
      {VectorObservation{x, x, 1e-3}, VectorObservation{y, x, 1e-3}},        // reference pair parallel
      {VectorObservation{Eigen::Vector3d::Zero(), x, 1e-3}, VectorObservation{y, y, 1e-3}},  // zero vector
      {VectorObservation{x, x, 0.0}, VectorObservation{y, y, 1e-3}},         // σ = 0
  }};
  for (const auto& c : cases) {
    const AttitudeSolution s = Triad(c[0], c[1]);
    EXPECT_FALSE(s.valid);
    EXPECT_EQ(s.q_IB.angularDistance(Eigen::Quaterniond::Identity()), 0.0);
    EXPECT_TRUE(s.P_B_rad2.allFinite());
  }
  // Just above the threshold (sin = 2e-3) it works.
  const Eigen::Vector3d near_x = Eigen::Vector3d(1, 2e-3, 0).normalized();
  EXPECT_TRUE(Triad({x, x, 1e-3}, {near_x, near_x, 1e-3}).valid);
}

TEST(estimation_triad, CovarianceOfOrthogonalVectorsAgainstHandValues) {
  // b1 = x, b2 = y: c = 0, s = 1, P = σ1² I + (σ2² − σ1²) x xᵀ = diag(σ2², σ1², σ1²).
  const double s1 = 1e-3, s2 = 5e-3;
  const Eigen::Matrix3d P = TriadCovariance(Eigen::Vector3d::UnitX(), s1, Eigen::Vector3d::UnitY(), s2);
  const Eigen::Matrix3d expected = Eigen::Vector3d(s2 * s2, s1 * s1, s1 * s1).asDiagonal();
  EXPECT_LT((P - expected).norm(), 1e-20);
}

TEST(estimation_triad, CovarianceMatchesTheMonteCarloSampleCovariance) {
  // 60° between the vectors (c = ½), σ1 = 1e-4, σ2 = 3e-4 rad: small enough for the first-order
  // formula (second-order terms ~σ² relative). Whitened by the formula, the sample covariance of
  // 20 000 errors is I ± √(2/N) ≈ 0.01 per element; tolerance 0.05 (5 standard errors).
  RandomStream rng(13, "triad");
  const double s1 = 1e-4, s2 = 3e-4;
  const Eigen::Quaterniond q_IB = test::RandomRotation(rng);
  const Eigen::Vector3d r1 = Eigen::Vector3d::UnitZ(), r2 = Eigen::Vector3d(std::sin(kPi / 3), 0, std::cos(kPi / 3));
  const Eigen::Vector3d b1 = q_IB.conjugate() * r1, b2 = q_IB.conjugate() * r2;
  constexpr int kN = 20000;
  Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
  for (int k = 0; k < kN; ++k) {
    const AttitudeSolution s =
        Triad({test::NoisyUnitVector(b1, s1, rng), r1, s1}, {test::NoisyUnitVector(b2, s2, rng), r2, s2});
    // δθ with q_true = q_est ⊗ exp(δθ/2).
    const Eigen::Vector3d e = RotationVectorFromQuaternion(s.q_IB.conjugate() * q_IB);
    sample += e * e.transpose() / kN;
  }
  const Eigen::Matrix3d P = TriadCovariance(b1, s1, b2, s2);
  const Eigen::Matrix3d W = P.llt().matrixL().solve(Eigen::Matrix3d::Identity());  // L⁻¹
  const Eigen::Matrix3d whitened = W * sample * W.transpose();
  EXPECT_LT((whitened - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 0.05) << whitened;
}

}  // namespace
}  // namespace magsim
