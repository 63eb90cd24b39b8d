// Davenport's q-method and QUEST of estimation/quest.hpp. Truth values: exact vectors made from a
// known rotation (both must return it, 180° rotations included); a planar case solved by hand (all
// vectors in the x–y plane: Wahba's gain for a rotation by φ about z is cos φ Σa b·r + sin φ Σa (r×b)_z,
// maximal at φ* = atan2(Σa (r×b)_z, Σa b·r), and with det of the planar block of B > 0 no rotation
// out of the plane does better); the two methods against each other on random noisy cases; Shuster's
// covariance by hand for two orthogonal vectors and against a Monte Carlo sample covariance; and the
// residual χ², whose mean over noisy cases must be its degrees of freedom 2N − 3.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

#include "core/constants.hpp"
#include "core/rotation_vector.hpp"
#include "estimation/quest.hpp"
#include "estimation_test_support.hpp"

namespace magsim {
namespace {

/// N observations of random reference directions seen at attitude q_IB with noise σ_i (exact: none),
/// the directions at least min_separation_rad apart (and from each other's opposite).
std::vector<VectorObservation> Observations(const Eigen::Quaterniond& q_IB, const std::vector<double>& sigmas,
                                            RandomStream& rng, bool exact, double min_separation_rad = 0.0) {
  std::vector<VectorObservation> obs;
  for (const double sigma : sigmas) {
    Eigen::Vector3d r = test::RandomUnitVector(rng);
    for (bool close = true; close;) {
      close = false;
      for (const VectorObservation& o : obs) close = close || std::abs(o.r_I.dot(r)) > std::cos(min_separation_rad);
      if (close) r = test::RandomUnitVector(rng);
    }
    const Eigen::Vector3d b = q_IB.conjugate() * r;
    obs.push_back({exact ? b : test::NoisyUnitVector(b, sigma, rng), r, sigma});
  }
  return obs;
}

TEST(estimation_quest, ExactVectorsGiveTheRotationBackWithBothMethods) {
  RandomStream rng(21, "quest");
  for (int k = 0; k < 300; ++k) {
    const Eigen::Quaterniond q_IB = test::RandomRotation(rng);
    const std::vector<VectorObservation> obs = Observations(q_IB, {1e-3, 2e-3, 5e-3}, rng, true);
    const AttitudeSolution quest = Quest(obs), q_method = DavenportQ(obs);
    ASSERT_TRUE(quest.valid && q_method.valid);
    // angularDistance compares up to the sign of q (q and −q are one rotation). Round-off grows like
    // 1/(eigenvalue gap) for close vectors: over 2000 random triples QUEST's worst was 1.4e-13 rad,
    // the q-method's 3.7e-14.
    EXPECT_LT(quest.q_IB.angularDistance(q_IB), 1e-12) << k;
    EXPECT_LT(q_method.q_IB.angularDistance(q_IB), 1e-12) << k;
  }
}

TEST(estimation_quest, HalfTurnsAreSolvedBySequentialRotations) {
  // q_4 = cos(90°) = 0: QUEST's (x, γ) vanishes in the original frame.
  RandomStream rng(22, "quest");
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                  Eigen::Vector3d(1, -2, 0.5).normalized()};
  for (const Eigen::Vector3d& axis : axes) {
    for (const double angle : {kPi, kPi - 1e-3, 150.0 * kDegToRad}) {
      const Eigen::Quaterniond q_IB(Eigen::AngleAxisd(angle, axis));
      const std::vector<VectorObservation> obs = Observations(q_IB, {1e-3, 1e-3}, rng, true);
      const AttitudeSolution s = Quest(obs);
      ASSERT_TRUE(s.valid);
      EXPECT_LT(s.q_IB.angularDistance(q_IB), 1e-12) << axis.transpose() << " " << angle;
    }
  }
}

TEST(estimation_quest, PlanarNoisyCaseAgainstTheHandSolution) {
  // Reference vectors at 0°, 70°, 200° in the x–y plane, weights from σ = 1, 2, 3 mrad; the body
  // vectors are the references turned by 0.4 rad about z plus in-plane errors of +2, −3, +1 mrad.
  const double sigmas[] = {1e-3, 2e-3, 3e-3}, dirs[] = {0.0, 70 * kDegToRad, 200 * kDegToRad},
               errors[] = {2e-3, -3e-3, 1e-3};
  std::vector<VectorObservation> obs;
  double sum_cos = 0.0, sum_sin = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d r(std::cos(dirs[i]), std::sin(dirs[i]), 0.0);
    const double turn = 0.4 + errors[i];
    const Eigen::Vector3d b(std::cos(dirs[i] + turn), std::sin(dirs[i] + turn), 0.0);
    obs.push_back({b, r, sigmas[i]});
    const double a = 1.0 / (sigmas[i] * sigmas[i]);  // normalisation does not move the maximum
    sum_cos += a * b.dot(r);
    sum_sin += a * r.cross(b).z();
  }
  const double phi = std::atan2(sum_sin, sum_cos);  // b ≈ R_z(φ) r, the active rotation: R_BI
  const Eigen::Quaterniond q_IB(Eigen::AngleAxisd(-phi, Eigen::Vector3d::UnitZ()));
  for (const AttitudeSolution& s : {Quest(obs), DavenportQ(obs)}) {
    ASSERT_TRUE(s.valid);
    EXPECT_LT(s.q_IB.angularDistance(q_IB), 1e-12);
  }
  // The hand value is the σ⁻²-weighted mean of the per-vector turns to first order: 0.4 + 1.57 mrad.
  EXPECT_NEAR(phi, 0.4 + (2e-3 / 1.0 - 3e-3 / 4.0 + 1e-3 / 9.0) / (1.0 + 1.0 / 4.0 + 1.0 / 9.0), 1e-6);
}

TEST(estimation_quest, QuestEqualsTheQMethodOnRandomNoisyCases) {
  // 2 to 6 vectors with σ from 1e-3 to 1e-2 rad, random attitudes (so some beyond the 145° where
  // QUEST turns the frame) and random reference directions at least 10° apart. (Closer pairs
  // leave the rotation about them weakly determined; the next test covers that.)
  RandomStream rng(23, "quest");
  double worst = 0.0;
  int turned = 0, compared = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Quaterniond q_IB = test::RandomRotation(rng);
    std::vector<double> sigmas(2 + k % 5);
    for (double& s : sigmas) s = std::pow(10.0, -3.0 + rng.Uniform());
    const std::vector<VectorObservation> obs = Observations(q_IB, sigmas, rng, false, 10.0 * kDegToRad);
    const AttitudeSolution quest = Quest(obs), q_method = DavenportQ(obs);
    ASSERT_TRUE(quest.valid && q_method.valid);
    worst = std::max(worst, quest.q_IB.angularDistance(q_method.q_IB));
    turned += std::abs(q_method.q_IB.w()) < kQuestMinScalar;
    ++compared;
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_EQ(compared, 2000);
  EXPECT_GT(turned, 200);  // the sequential-rotation branch was exercised
}

TEST(estimation_quest, QuestAgreesWithTheQMethodFarInsideTheUncertaintyForDisparateWeights) {
  // σ from 1e-4 to 1e-2 rad within a case (weights up to 1e4 apart), directions at random (pairs
  // as close as they come). Then λ_max can come within
  // ~1e-6 of K's next eigenvalue, and any solution (the q-method's eigenvector too) moves by
  // round-off / gap: differences up to 1e-5 rad were seen. Such a small gap means the attitude is
  // poorly determined about that axis, so the difference is measured in the solution's own
  // standard deviations (whitened by P): below 1e-6 σ.
  RandomStream rng(25, "quest");
  double worst_rad = 0.0, worst_sigma = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Quaterniond q_IB = test::RandomRotation(rng);
    std::vector<double> sigmas(2 + k % 5);
    for (double& s : sigmas) s = std::pow(10.0, -4.0 + 2.0 * rng.Uniform());
    const std::vector<VectorObservation> obs = Observations(q_IB, sigmas, rng, false);
    const AttitudeSolution quest = Quest(obs), q_method = DavenportQ(obs);
    ASSERT_EQ(quest.valid, q_method.valid);
    if (!q_method.valid) continue;
    const Eigen::Vector3d d = RotationVectorFromQuaternion(q_method.q_IB.conjugate() * quest.q_IB);
    worst_rad = std::max(worst_rad, d.norm());
    worst_sigma = std::max(worst_sigma, std::sqrt(d.dot(q_method.P_B_rad2.llt().solve(d))));
  }
  EXPECT_LT(worst_sigma, 1e-6);
  EXPECT_LT(worst_rad, 1e-4);
}

TEST(estimation_quest, ShusterCovarianceOfTwoOrthogonalVectorsAgainstHandValues) {
  // Information σ1⁻² (I − x xᵀ) + σ2⁻² (I − y yᵀ) = diag(σ2⁻², σ1⁻², σ1⁻² + σ2⁻²).
  const double s1 = 1e-3, s2 = 4e-3;
  const std::array<VectorObservation, 2> obs{VectorObservation{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(), s1},
                                             VectorObservation{Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), s2}};
  const Eigen::Matrix3d expected = Eigen::Vector3d(s2 * s2, s1 * s1, 1.0 / (1.0 / (s1 * s1) + 1.0 / (s2 * s2))).asDiagonal();
  for (const AttitudeSolution& s : {Quest(obs), DavenportQ(obs)}) {
    ASSERT_TRUE(s.valid);
    EXPECT_LT((s.P_B_rad2 - expected).norm(), 1e-20);
  }
}

TEST(estimation_quest, CovarianceAndResidualChi2MatchTheMonteCarlo) {
  // Three vectors, σ = 1e-4, 2e-4, 4e-4 rad. The whitened sample covariance of 20 000 errors is
  // I ± √(2/N) ≈ 0.01 per element (tolerance 0.05, 5 standard errors); the mean residual χ² must be
  // 2N − 3 = 3 ± √(2·3/20000) ≈ 0.017 (tolerance 0.1).
  RandomStream rng(24, "quest");
  const Eigen::Quaterniond q_IB = test::RandomRotation(rng);
  const std::vector<VectorObservation> exact = Observations(q_IB, {1e-4, 2e-4, 4e-4}, rng, true);
  constexpr int kN = 20000;
  Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
  double chi2 = 0.0;
  for (int k = 0; k < kN; ++k) {
    std::vector<VectorObservation> obs = exact;
    for (VectorObservation& o : obs) o.b_B = test::NoisyUnitVector(o.b_B, o.sigma_rad, rng);
    const AttitudeSolution s = Quest(obs);
    const Eigen::Vector3d e = RotationVectorFromQuaternion(s.q_IB.conjugate() * q_IB);
    sample += e * e.transpose() / kN;
    chi2 += s.residual_chi2 / kN;
  }
  const Eigen::Matrix3d P = ShusterCovariance(exact).P_B_rad2;
  const Eigen::Matrix3d W = P.llt().matrixL().solve(Eigen::Matrix3d::Identity());
  EXPECT_LT((W * sample * W.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_NEAR(chi2, 3.0, 0.1);
}

TEST(estimation_quest, DegenerateInputsAreInvalidNeverNaN) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  const std::vector<std::vector<VectorObservation>> cases{
      {{x, x, 1e-3}},                                    // one vector
      {{x, x, 1e-3}, {-x, y, 1e-3}},                     // body vectors (anti)parallel
      {{x, x, 1e-3}, {x, y, 1e-3}, {x, -y, 1e-3}},       // all body vectors parallel
      {{x, x, 1e-3}, {y, x, 1e-3}},                      // reference vectors parallel
      {{x, x, 1e-3}, {y, y, -1e-3}},                     // σ < 0
      {{x, x, 1e-3}, {Eigen::Vector3d::Zero(), y, 1e-3}},  // zero vector
  };
  for (const auto& obs : cases) {
    for (const AttitudeSolution& s : {Quest(obs), DavenportQ(obs)}) {
      EXPECT_FALSE(s.valid);
      EXPECT_EQ(s.q_IB.angularDistance(Eigen::Quaterniond::Identity()), 0.0);
      EXPECT_TRUE(s.P_B_rad2.allFinite());
    }
  }
}

}  // namespace
}  // namespace magsim
