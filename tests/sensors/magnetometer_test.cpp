// Magnetometer reading model (docs/conventions.md "Sensors, laws and orbits"). Truth values:
// hand-computed readings for bias, scale, misalignment, quantization, saturation and rod coupling;
// for the noise, the sampling distribution of the mean (σ/√N) and of the standard deviation
// (≈ σ/√(2N)) of N independent Gaussian draws.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "sensors/magnetometer.hpp"

namespace magsim {
namespace {

constexpr double kNt = 1e-9;  // one nanotesla [T]
// Round-off of a reading of ~5e-5 T after a few operations: a few ulps (1 ulp ≈ 7e-21 T).
constexpr double kTolReading_T = 1e-18;
const Eigen::Vector3d kField_T(20000 * kNt, -5000 * kNt, 40000 * kNt);
const Eigen::Vector3d kRodsOff = Eigen::Vector3d::Zero();

TEST(sensors_magnetometer, IdealSensorReturnsTheTrueFieldBitForBit) {
  RandomStream noise(1, "magnetometer");
  const Magnetometer m(MagnetometerConfig{});
  const Eigen::Vector3d b = m.Read(kField_T, Eigen::Vector3d(10, 20, 30), noise);
  EXPECT_EQ(b, kField_T);
}

TEST(sensors_magnetometer, BiasAndScaleAgainstHandValues) {
  MagnetometerConfig c;
  c.bias_T = {100 * kNt, -200 * kNt, 0};
  c.scale_factor = {0.01, 0, -0.02};
  RandomStream noise(1, "magnetometer");
  const Eigen::Vector3d b = Magnetometer(c).Read(kField_T, kRodsOff, noise);
  // x: 20000·1.01 + 100 = 20300; y: −5000 − 200 = −5200; z: 40000·0.98 = 39200 nT.
  EXPECT_NEAR(b.x(), 20300 * kNt, kTolReading_T);
  EXPECT_NEAR(b.y(), -5200 * kNt, kTolReading_T);
  EXPECT_NEAR(b.z(), 39200 * kNt, kTolReading_T);
}

TEST(sensors_magnetometer, MisalignmentIsThePassive321Rotation) {
  // A 90° misalignment about z (the first 3-2-1 rotation): R3(90°) = [[0,1,0],[−1,0,0],[0,0,1]],
  // so the sensor reads (B_y, −B_x, B_z). Then a 90° about x alone: R1 = [[1,0,0],[0,0,1],[0,−1,0]],
  // reading (B_x, B_z, −B_y). Large angles make the hand values exact; the model is the same.
  MagnetometerConfig c;
  c.misalignment_rad = {0, 0, 90 * kDegToRad};
  RandomStream noise(1, "magnetometer");
  Eigen::Vector3d b = Magnetometer(c).Read(kField_T, kRodsOff, noise);
  EXPECT_NEAR(b.x(), kField_T.y(), kTolReading_T);
  EXPECT_NEAR(b.y(), -kField_T.x(), kTolReading_T);
  EXPECT_NEAR(b.z(), kField_T.z(), kTolReading_T);
  c.misalignment_rad = {90 * kDegToRad, 0, 0};
  b = Magnetometer(c).Read(kField_T, kRodsOff, noise);
  EXPECT_NEAR(b.x(), kField_T.x(), kTolReading_T);
  EXPECT_NEAR(b.y(), kField_T.z(), kTolReading_T);
  EXPECT_NEAR(b.z(), -kField_T.y(), kTolReading_T);
  // A small angle ε about y (pitch): R2(ε) ≈ [[1,0,−ε],[0,1,0],[ε,0,1]] to first order; the
  // neglected second-order term is ε²/2·|B|, so ε²·|B| bounds the difference.
  const double eps = 1e-4;
  c.misalignment_rad = {0, eps, 0};
  b = Magnetometer(c).Read(kField_T, kRodsOff, noise);
  EXPECT_NEAR(b.x(), kField_T.x() - eps * kField_T.z(), eps * eps * kField_T.norm());
  EXPECT_NEAR(b.z(), kField_T.z() + eps * kField_T.x(), eps * eps * kField_T.norm());
}

TEST(sensors_magnetometer, QuantizationRoundsToTheNearestStep) {
  MagnetometerConfig c;
  c.resolution_T = 5 * kNt;
  RandomStream noise(1, "magnetometer");
  const Eigen::Vector3d b = Magnetometer(c).Read(Eigen::Vector3d(12.4, 12.6, -7.6) * kNt, kRodsOff, noise);
  EXPECT_NEAR(b.x(), 10 * kNt, kTolReading_T);
  EXPECT_NEAR(b.y(), 15 * kNt, kTolReading_T);
  EXPECT_NEAR(b.z(), -10 * kNt, kTolReading_T);
}

TEST(sensors_magnetometer, SaturationClipsEachAxisToTheRange) {
  MagnetometerConfig c;
  c.range_T = 50000 * kNt;
  RandomStream noise(1, "magnetometer");
  const Eigen::Vector3d b = Magnetometer(c).Read(Eigen::Vector3d(60000, -70000, 100) * kNt, kRodsOff, noise);
  EXPECT_EQ(b.x(), 50000 * kNt);
  EXPECT_EQ(b.y(), -50000 * kNt);
  EXPECT_NEAR(b.z(), 100 * kNt, kTolReading_T);
}

TEST(sensors_magnetometer, RodCouplingAddsTheMatrixTimesTheDipole) {
  MagnetometerConfig c;
  c.rod_coupling_T_per_Am2 = {10 * kNt, 0, 1 * kNt, 0, 0, 0, -2 * kNt, 0, 5 * kNt};
  RandomStream noise(1, "magnetometer");
  const Magnetometer m(c);
  const Eigen::Vector3d rods(3.0, 0.0, -4.0);
  const Eigen::Vector3d b = m.Read(kField_T, rods, noise);
  // C·m = (10·3 + 1·(−4), 0, −2·3 + 5·(−4)) = (26, 0, −26) nT.
  EXPECT_NEAR(b.x() - kField_T.x(), 26 * kNt, kTolReading_T);
  EXPECT_NEAR(b.y() - kField_T.y(), 0.0, kTolReading_T);
  EXPECT_NEAR(b.z() - kField_T.z(), -26 * kNt, kTolReading_T);
  EXPECT_NEAR((m.Read(kField_T, kRodsOff, noise) - kField_T).norm(), 0.0, kTolReading_T);  // rods off: no offset
}

TEST(sensors_magnetometer, NoiseMeanAndSigmaWithinTheirSamplingErrors) {
  MagnetometerConfig c;
  c.noise_T = 100 * kNt;
  c.bias_T = {0, 50 * kNt, 0};
  RandomStream noise(2026, "magnetometer");
  const Magnetometer m(c);
  constexpr int kSamples = 40000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  double cross = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Vector3d e = m.Read(kField_T, kRodsOff, noise) - kField_T;
    sum += e;
    sum2 += e.cwiseProduct(e);
    cross += (e.x()) * (e.z());
  }
  const Eigen::Vector3d mean = sum / kSamples;
  const Eigen::Vector3d expected_mean(0, 50 * kNt, 0);
  // 4 standard errors: a false failure once in ~16 000 runs per axis, and the seed is fixed.
  const double mean_tol = 4.0 * c.noise_T / std::sqrt(kSamples);
  const double sigma_tol = 4.0 * c.noise_T / std::sqrt(2.0 * kSamples);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean[i], expected_mean[i], mean_tol) << "axis " << i;
    const double sigma = std::sqrt(sum2[i] / kSamples - mean[i] * mean[i]);
    EXPECT_NEAR(sigma, c.noise_T, sigma_tol) << "axis " << i;
  }
  // Axes independent: the correlation of x and z errors is within 4/√N of 0.
  EXPECT_NEAR(cross / kSamples / (c.noise_T * c.noise_T), 0.0, 4.0 / std::sqrt(kSamples));
}

}  // namespace
}  // namespace magsim
