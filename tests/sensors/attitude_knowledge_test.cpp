// Attitude knowledge. Truth values: with noise 0 the estimate is the truth bit for bit (the stated
// contract); with noise σ the per-angle error has mean 0 and standard deviation σ within 4 standard
// errors, and R_BI_est equals R_BO(estimate)·R_OI (the definition, docs/conventions.md).
#include <gtest/gtest.h>

#include <cmath>

#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "sensors/attitude_knowledge.hpp"

namespace magsim {
namespace {

const Eigen::Vector3d kAngles(0.05, -0.02, 0.1);

Eigen::Matrix3d SomeR_OI() { return R_BO_Nonlinear({0.3, -0.4, 1.2}); }

TEST(sensors_attitude_knowledge, ZeroNoiseIsTheTruth) {
  RandomStream noise(1, "attitude");
  const Eigen::Matrix3d R_BI = R_BO_Nonlinear({kAngles.x(), kAngles.y(), kAngles.z()}) * SomeR_OI();
  const AttitudeEstimate e = AttitudeKnowledge(AttitudeKnowledgeConfig{.noise_rad = 0.0}).Estimate(kAngles, SomeR_OI(), R_BI, noise);
  EXPECT_EQ(e.angles_rad, kAngles);
  EXPECT_EQ(e.R_BI, R_BI);
}

TEST(sensors_attitude_knowledge, NoiseStatisticsAndRotation) {
  const double sigma = 0.5 * kDegToRad;
  RandomStream noise(99, "attitude");
  const AttitudeKnowledge k(AttitudeKnowledgeConfig{.noise_rad = sigma});
  constexpr int kN = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (int i = 0; i < kN; ++i) {
    const AttitudeEstimate e = k.Estimate(kAngles, SomeR_OI(), Eigen::Matrix3d::Identity(), noise);
    const Eigen::Vector3d d = e.angles_rad - kAngles;
    sum += d;
    sum2 += d.cwiseProduct(d);
    if (i == 0) {
      const Eigen::Matrix3d expected =
          R_BO_Nonlinear({e.angles_rad.x(), e.angles_rad.y(), e.angles_rad.z()}) * SomeR_OI();
      EXPECT_LT((e.R_BI - expected).norm(), 1e-15);
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(sum[i] / kN, 0.0, 4.0 * sigma / std::sqrt(kN));
    EXPECT_NEAR(std::sqrt(sum2[i] / kN), sigma, 4.0 * sigma / std::sqrt(2.0 * kN));
  }
}

}  // namespace
}  // namespace magsim
