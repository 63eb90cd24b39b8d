// Gyro model of sensors/gyro.hpp. Truth values: hand-computed readings for bias, scale factor,
// quantisation and saturation; the unit conversions written out (√h = 60 √s, h^1.5 = 216 000 s^1.5);
// and, for the noise, the Allan variance of the continuous Farrenkopf model,
//   σ_A²(τ) = σ_v²/τ + σ_u² τ/3   (IEEE Std 952-1997, Allan variance annex),
// which the discrete simulation must reproduce at every τ = mΔt, computed here from a long record.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "input_error_message.hpp"
#include "sensors/gyro.hpp"

namespace magsim {
namespace {

// Round-off of a rate of ~0.3 rad/s after a few operations.
constexpr double kTolRate_rad_s = 1e-16;

TEST(sensors_gyro, IdealGyroReturnsTheTrueRateBitForBitWithoutDraws) {
  GyroConfig c;
  Gyro gyro(c);
  RandomStream noise(3, "gyro"), untouched(3, "gyro");
  const Eigen::Vector3d w(0.01, -0.2, 0.3);
  const GyroReading r = gyro.Sample(0.1, w, noise);
  EXPECT_EQ(r.w_B_rad_s, w);
  EXPECT_TRUE(r.valid);
  EXPECT_FALSE(r.saturated);
  EXPECT_EQ(r.t_s, 0.1);
  EXPECT_EQ(noise.Gaussian(), untouched.Gaussian());  // no deviate was drawn
  EXPECT_FALSE(GyroReading{}.valid);
}

TEST(sensors_gyro, UnitConversionsAgainstHandValues) {
  // 1 deg/√h = (π/180) rad / (60 √s); 1 deg/h^1.5 = (π/180) rad / (216000 s^1.5); 1 deg/h = (π/180)/3600 rad/s.
  EXPECT_DOUBLE_EQ(RadPerSqrtSFromDegPerSqrtH(1.0), kPi / 180.0 / 60.0);
  EXPECT_DOUBLE_EQ(RadPerS1p5FromDegPerH1p5(1.0), kPi / 180.0 / 216000.0);
  EXPECT_DOUBLE_EQ(RadPerSFromDegPerH(3600.0), kPi / 180.0);
}

TEST(sensors_gyro, InitialBiasAndScaleFactorAgainstHandValues) {
  GyroConfig c;
  c.initial_bias_deg_h = {3600.0, -7200.0, 0.0};  // 1 °/s, −2 °/s, 0
  c.scale_factor = {0.01, 0.0, -0.02};
  Gyro gyro(c);
  RandomStream noise(1, "gyro");
  const Eigen::Vector3d w(0.1, -0.2, 0.3);
  const GyroReading r = gyro.Sample(0.1, w, noise);
  // No rate random walk: β_{k+1} = β_k, so ½(β_k + β_{k+1}) = β_0; reading = (1 + s)(ω + β_0).
  EXPECT_NEAR(r.w_B_rad_s.x(), 1.01 * (0.1 + kDegToRad), kTolRate_rad_s);
  EXPECT_NEAR(r.w_B_rad_s.y(), -0.2 - 2.0 * kDegToRad, kTolRate_rad_s);
  EXPECT_NEAR(r.w_B_rad_s.z(), 0.98 * 0.3, kTolRate_rad_s);
  EXPECT_NEAR(gyro.bias_rad_s().x(), kDegToRad, 1e-18);
}

TEST(sensors_gyro, QuantisationRoundsAndSaturationClipsEachAxis) {
  GyroConfig c;
  c.resolution_deg_s = 0.5;
  c.range_deg_s = 10.0;
  Gyro gyro(c);
  RandomStream noise(1, "gyro");
  // 1.2 → 1.0, 1.3 → 1.5, −0.74 → −0.5 (°/s): nearest multiple of 0.5.
  GyroReading r = gyro.Sample(0.1, Eigen::Vector3d(1.2, 1.3, -0.74) * kDegToRad, noise);
  EXPECT_NEAR(r.w_B_rad_s.x(), 1.0 * kDegToRad, kTolRate_rad_s);
  EXPECT_NEAR(r.w_B_rad_s.y(), 1.5 * kDegToRad, kTolRate_rad_s);
  EXPECT_NEAR(r.w_B_rad_s.z(), -0.5 * kDegToRad, kTolRate_rad_s);
  EXPECT_FALSE(r.saturated);
  r = gyro.Sample(0.2, Eigen::Vector3d(12.0, -30.0, 9.9) * kDegToRad, noise);
  EXPECT_NEAR(r.w_B_rad_s.x(), 10.0 * kDegToRad, kTolRate_rad_s);
  EXPECT_NEAR(r.w_B_rad_s.y(), -10.0 * kDegToRad, kTolRate_rad_s);
  EXPECT_NEAR(r.w_B_rad_s.z(), 10.0 * kDegToRad, kTolRate_rad_s);  // 9.9 rounds to 10.0, within range
  EXPECT_TRUE(r.saturated);
}

TEST(sensors_gyro, ValidateNamesTheFieldAndTheRule) {
  GyroConfig c;
  EXPECT_NO_THROW(c.Validate());
  c.sample_period_s = 0.0;
  EXPECT_EQ(magsim_test::InputErrorMessage([&] { c.Validate(); }), "sample_period_s: must be in [1e-04, 10] s, got 0");
  c = GyroConfig{};
  c.scale_factor[1] = 0.2;
  EXPECT_THROW(c.Validate(), InputError);
  c = GyroConfig{};
  c.range_deg_s = 0.0;
  EXPECT_THROW(c.Validate(), InputError);
  c = GyroConfig{};
  c.arw_deg_per_sqrt_h = std::nan("");
  EXPECT_THROW(c.Validate(), InputError);
}

/// Overlapping Allan variance (IEEE Std 952-1997) of a rate record at τ = m Δt, from the integrated
/// angle θ_k = Δt Σ_{j<k} ω_j:  σ_A² = Σ_k (θ_{k+2m} − 2 θ_{k+m} + θ_k)² / (2 τ² (N − 2m + 1)).
double OverlappingAllanVariance(const std::vector<double>& theta, int m, double dt) {
  const std::size_t n = theta.size() - 1, step = static_cast<std::size_t>(m);
  double sum = 0.0;
  for (std::size_t k = 0; k + 2 * step <= n; ++k) {
    const double d = theta[k + 2 * step] - 2.0 * theta[k + step] + theta[k];
    sum += d * d;
  }
  const double tau = m * dt;
  return sum / (2.0 * tau * tau * static_cast<double>(n - 2 * step + 1));
}

TEST(sensors_gyro, AllanDeviationRecoversArwAndRrwFromALongRecord) {
  // The model has no time scale of its own besides τ_c = √3 σ_v/σ_u, where the two terms cross, so
  // it is tested time-scaled: τ_c = 1 s with Δt = 0.01 s resolves the ARW slope (τ ≪ τ_c) and the
  // RRW slope (τ ≫ τ_c) with 2·10⁶ samples (2·10⁴ τ_c) per axis, three axes averaged.
  GyroConfig c;
  c.arw_deg_per_sqrt_h = 0.05;
  const double sigma_v = RadPerSqrtSFromDegPerSqrtH(c.arw_deg_per_sqrt_h);
  const double sigma_u_target = std::sqrt(3.0) * sigma_v / 1.0;
  c.rrw_deg_per_h_1p5 = sigma_u_target / RadPerS1p5FromDegPerH1p5(1.0);
  c.sample_period_s = 0.01;
  Gyro gyro(c);
  const double sigma_u = gyro.rrw_rad_per_s_1p5();
  RandomStream noise(20, "gyro");
  constexpr int kSamples = 2'000'000;
  std::vector<std::vector<double>> theta(3, std::vector<double>(kSamples + 1, 0.0));
  for (int k = 0; k < kSamples; ++k) {
    const GyroReading r = gyro.Sample((k + 1) * c.sample_period_s, Eigen::Vector3d::Zero(), noise);
    for (int a = 0; a < 3; ++a) theta[a][k + 1] = theta[a][k] + r.w_B_rad_s[a] * c.sample_period_s;
  }
  // Octave-spaced cluster sizes from Δt to 40.96 s (≥ 488 clusters at the longest).
  std::vector<double> tau, avar;
  for (int m = 1; m <= 4096; m *= 2) {
    double v = 0.0;
    for (int a = 0; a < 3; ++a) v += OverlappingAllanVariance(theta[a], m, c.sample_period_s) / 3.0;
    tau.push_back(m * c.sample_period_s);
    avar.push_back(v);
  }
  // Least squares for (σ_v², σ_u²/3) in σ_A² = σ_v²/τ + (σ_u²/3) τ, residuals relative to σ_A².
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < tau.size(); ++i) {
    const Eigen::Vector2d row(1.0 / tau[i] / avar[i], tau[i] / avar[i]);
    normal += row * row.transpose();
    rhs += row;  // the target avar[i]/avar[i] = 1
  }
  const Eigen::Vector2d fit = normal.ldlt().solve(rhs);
  const double sigma_v_fit = std::sqrt(fit[0]), sigma_u_fit = std::sqrt(3.0 * fit[1]);
  // Tolerance 3 %: over seeds 1–8 the fitted values scatter within 1.3 % (the fit averages 13
  // points, most of them with thousands of clusters).
  EXPECT_NEAR(sigma_v_fit / sigma_v, 1.0, 0.03);
  EXPECT_NEAR(sigma_u_fit / sigma_u, 1.0, 0.03);
  // The slopes of log σ_A against log τ at both ends: −½ (ARW, τ = 0.01 → 0.04 s, where the RRW term
  // is 1e-4 of the total) and +½ (RRW, τ = 10.24 → 40.96 s, where ARW is < 1 %).
  const double slope_short = 0.5 * std::log(avar[2] / avar[0]) / std::log(tau[2] / tau[0]);
  const double slope_long = 0.5 * std::log(avar[12] / avar[10]) / std::log(tau[12] / tau[10]);
  EXPECT_NEAR(slope_short, -0.5, 0.01);
  EXPECT_NEAR(slope_long, 0.5, 0.05);  // seeds 1–8 and 20: 0.480 to 0.516
  // Every point against the closed form. The estimate's scatter grows with τ (fewer clusters, and
  // RRW's are correlated): over seeds 1–8 it stays within 2.2 % up to τ = 20.48 s (≥ 977 clusters)
  // and reaches 3.8 % at 40.96 s; this seed's points there are −3.2 % and −6.5 %. Tolerances 5 % and
  // 10 %.
  for (std::size_t i = 0; i < tau.size(); ++i) {
    const double expected = sigma_v * sigma_v / tau[i] + sigma_u * sigma_u * tau[i] / 3.0;
    EXPECT_NEAR(avar[i] / expected, 1.0, tau[i] < 30.0 ? 0.05 : 0.10) << "tau = " << tau[i];
  }
}

}  // namespace
}  // namespace magsim
