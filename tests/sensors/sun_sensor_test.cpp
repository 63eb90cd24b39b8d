// Coarse and fine sun sensors of sensors/sun_sensor.hpp. Truth values: the cosine law c = ν cos θ
// and the FOV rules written out by hand; the least-squares direction, which is exact for noise-free
// heads (a linear system with the exact solution ν s); hand-computed two-axis angles
// (α = atan(s_x/s_z), β = atan(s_y/s_z)) and rotations by 90° whose matrices are exact; for the noise,
// the sample standard deviation of N Gaussian draws (≈ σ (1 ± 1/√(2N))).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/elementary_rotations.hpp"
#include "core/input_error.hpp"
#include "input_error_message.hpp"
#include "sensors/sun_sensor.hpp"

namespace magsim {
namespace {

// Round-off of unit vectors after a 3×3 solve or a few rotations.
constexpr double kTolUnit = 1e-14;

/// Six heads on the faces of a cube, FOV 90°: a generic Sun lights exactly three.
CoarseSunSensorConfig CubeHeads() {
  CoarseSunSensorConfig c;
  c.head_normals_B = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                      -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  c.fov_half_angle_rad = kPi / 2.0;
  c.detection_threshold = 0.0;
  return c;
}

TEST(sensors_coarse_sun, EachHeadFollowsTheCosineLawScaledByTheIlluminatedFraction) {
  CoarseSunSensorConfig c = CubeHeads();
  const CoarseSunSensor sensor(c);
  RandomStream noise(1, "css");
  const Eigen::Vector3d s = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (const double nu : {1.0, 0.7}) {
    const CoarseSunReading r = sensor.Read(5.0, s, nu, noise);
    EXPECT_EQ(r.t_s, 5.0);
    EXPECT_EQ(r.head_count, 6);
    EXPECT_NEAR(r.head_output[0], nu * s.x(), 1e-16);   // +x sees cos θ = s_x
    EXPECT_EQ(r.head_output[1], 0.0);                   // −x: Sun behind
    EXPECT_EQ(r.head_output[2], 0.0);                   // +y: Sun behind
    EXPECT_NEAR(r.head_output[3], nu * -s.y(), 1e-16);  // −y
    EXPECT_NEAR(r.head_output[4], nu * s.z(), 1e-16);   // +z
    EXPECT_EQ(r.head_output[5], 0.0);
    EXPECT_EQ(r.heads_used, 3);
  }
}

TEST(sensors_coarse_sun, FovEdgeCutsTheHeadOff) {
  CoarseSunSensorConfig c = CubeHeads();
  c.fov_half_angle_rad = 60.0 * kDegToRad;
  const CoarseSunSensor sensor(c);
  RandomStream noise(1, "css");
  // Sun 59.9° and 60.1° off +z in the x–z plane: +z sees cos θ inside, nothing outside.
  const double inside = 59.9 * kDegToRad, outside = 60.1 * kDegToRad;
  EXPECT_NEAR(sensor.Read(0, Eigen::Vector3d(std::sin(inside), 0, std::cos(inside)), 1.0, noise).head_output[4],
              std::cos(inside), 1e-16);
  EXPECT_EQ(sensor.Read(0, Eigen::Vector3d(std::sin(outside), 0, std::cos(outside)), 1.0, noise).head_output[4], 0.0);
}

TEST(sensors_coarse_sun, LeastSquaresDirectionIsExactForNoiseFreeHeads) {
  RandomStream noise(1, "css");
  // The cube (exactly three heads lit) and eight heads on the cube's corners with 80° FOV (three to
  // seven lit, depending on the direction), for directions spread over the sphere.
  CoarseSunSensorConfig corners;
  for (int i = 0; i < 8; ++i) {
    corners.head_normals_B.push_back(Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  }
  corners.fov_half_angle_rad = 80.0 * kDegToRad;
  corners.detection_threshold = 0.0;
  int checked = 0;
  for (const CoarseSunSensorConfig& c : {CubeHeads(), corners}) {
    const CoarseSunSensor sensor(c);
    for (int k = 0; k < 200; ++k) {
      // A spiral over the sphere (golden-angle steps), avoiding nothing.
      const double z = 1.0 - (k + 0.5) / 100.0, phi = k * 2.399963229728653;
      const Eigen::Vector3d s(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
      const CoarseSunReading r = sensor.Read(0.0, s, 0.8, noise);
      if (r.heads_used < 3) continue;  // too few heads in view: invalid, checked below
      ASSERT_TRUE(r.valid) << k;
      EXPECT_LT((r.s_B - s).norm(), kTolUnit) << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);  // most directions of both layouts are seen by ≥ 3 spanning heads
}

TEST(sensors_coarse_sun, FewerThanThreeHeadsOrEclipseIsInvalid) {
  const CoarseSunSensor sensor(CubeHeads());
  RandomStream noise(1, "css");
  // Along +x only the +x head is lit (cos θ = 0 on ±y, ±z).
  CoarseSunReading r = sensor.Read(0, Eigen::Vector3d::UnitX(), 1.0, noise);
  EXPECT_EQ(r.heads_used, 1);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.s_B, Eigen::Vector3d::Zero());
  // A generic direction in the penumbra below the threshold (0.5 by default) and in umbra.
  const Eigen::Vector3d s = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  EXPECT_TRUE(sensor.Read(0, s, 0.5, noise).valid);
  EXPECT_FALSE(sensor.Read(0, s, 0.49, noise).valid);
  EXPECT_FALSE(sensor.Read(0, s, 0.0, noise).valid);
}

TEST(sensors_coarse_sun, BiasAddsToEveryHeadAndNoiseHasItsSigma) {
  CoarseSunSensorConfig c = CubeHeads();
  c.bias = 0.02;
  c.noise = 0.01;
  const CoarseSunSensor sensor(c);
  RandomStream noise(4, "css");
  const Eigen::Vector3d s = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  constexpr int kN = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < kN; ++k) {
    const double e = sensor.Read(0, s, 1.0, noise).head_output[0] - (s.x() + c.bias);
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / kN, sd = std::sqrt(sum2 / kN - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * c.noise / std::sqrt(kN));              // 4 standard errors
  EXPECT_NEAR(sd / c.noise, 1.0, 4.0 / std::sqrt(2.0 * kN));           // 4 standard errors of σ̂
}

TEST(sensors_coarse_sun, ValidateNamesTheField) {
  CoarseSunSensorConfig c = CubeHeads();
  EXPECT_NO_THROW(c.Validate());
  c.head_normals_B.resize(2);
  EXPECT_EQ(magsim_test::InputErrorMessage([&] { c.Validate(); }), "head_normals_B: must list 3 to 16 heads, got 2");
  c = CubeHeads();
  c.head_normals_B[3] = Eigen::Vector3d::Zero();
  EXPECT_THROW(c.Validate(), InputError);
  c = CubeHeads();
  c.min_illuminated_fraction = 0.0;
  EXPECT_THROW(c.Validate(), InputError);
}

TEST(sensors_fine_sun, TwoAxisAnglesAndDirectionAgainstHandValues) {
  FineSunSensorConfig c;
  const FineSunSensor sensor(c);
  RandomStream noise(1, "fss");
  // s ∝ (tan 10°, tan 20°, 1) has α = 10°, β = 20° by definition.
  const Eigen::Vector3d s = Eigen::Vector3d(std::tan(10 * kDegToRad), std::tan(20 * kDegToRad), 1.0).normalized();
  const FineSunReading r = sensor.Read(2.0, s, 1.0, noise);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.t_s, 2.0);
  EXPECT_NEAR(r.alpha_rad, 10 * kDegToRad, 1e-15);
  EXPECT_NEAR(r.beta_rad, 20 * kDegToRad, 1e-15);
  EXPECT_LT((r.s_B - s).norm(), kTolUnit);
}

TEST(sensors_fine_sun, MountingTurnsTheBoresight) {
  // Mounting pitch 90°: R_SB = R2(90°), so the boresight z_S is R2(90°)ᵀ e_z = +x_B.
  FineSunSensorConfig c;
  c.mounting_rad = {0.0, kPi / 2.0, 0.0};
  const FineSunSensor sensor(c);
  RandomStream noise(1, "fss");
  FineSunReading r = sensor.Read(0, Eigen::Vector3d::UnitX(), 1.0, noise);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.alpha_rad, 0.0, 1e-15);
  EXPECT_NEAR(r.beta_rad, 0.0, 1e-15);
  EXPECT_LT((r.s_B - Eigen::Vector3d::UnitX()).norm(), kTolUnit);
  EXPECT_FALSE(sensor.Read(0, Eigen::Vector3d::UnitZ(), 1.0, noise).valid);  // 90° off the boresight
  // A general mounting: R_SB = R1(φ) R2(θ) R3(ψ) (the 3-2-1 definition, built here from the
  // elementary rotations). Directions with angles (a, b) in S across the FOV come back exactly.
  c.mounting_rad = {0.3, -0.2, 1.1};
  const FineSunSensor turned(c);
  const Eigen::Matrix3d R_SB = R1(0.3) * R2(-0.2) * R3(1.1);
  for (double a = -50; a <= 50; a += 25) {
    for (double b = -50; b <= 50; b += 25) {
      const Eigen::Vector3d s_S = Eigen::Vector3d(std::tan(a * kDegToRad), std::tan(b * kDegToRad), 1.0).normalized();
      const Eigen::Vector3d s_B = R_SB.transpose() * s_S;
      r = turned.Read(0, s_B, 1.0, noise);
      ASSERT_TRUE(r.valid) << a << " " << b;
      EXPECT_NEAR(r.alpha_rad, a * kDegToRad, 1e-14);
      EXPECT_NEAR(r.beta_rad, b * kDegToRad, 1e-14);
      EXPECT_LT((r.s_B - s_B).norm(), kTolUnit);
    }
  }
}

TEST(sensors_fine_sun, SquareFovEdgesAndSunBehindAreInvalid) {
  FineSunSensorConfig c;
  c.fov_half_angle_rad = 30.0 * kDegToRad;
  const FineSunSensor sensor(c);
  RandomStream noise(1, "fss");
  const auto at = [](double a_deg, double b_deg) {
    return Eigen::Vector3d(std::tan(a_deg * kDegToRad), std::tan(b_deg * kDegToRad), 1.0).normalized();
  };
  EXPECT_TRUE(sensor.Read(0, at(29.99, 0), 1.0, noise).valid);
  EXPECT_FALSE(sensor.Read(0, at(30.01, 0), 1.0, noise).valid);
  EXPECT_TRUE(sensor.Read(0, at(0, -29.99), 1.0, noise).valid);
  EXPECT_FALSE(sensor.Read(0, at(0, -30.01), 1.0, noise).valid);
  // The corner (29.99°, 29.99°) is inside the square although 42° off the boresight.
  EXPECT_TRUE(sensor.Read(0, at(29.99, 29.99), 1.0, noise).valid);
  EXPECT_FALSE(sensor.Read(0, -Eigen::Vector3d::UnitZ(), 1.0, noise).valid);  // behind: s_z < 0
  EXPECT_FALSE(sensor.Read(0, Eigen::Vector3d::UnitX(), 1.0, noise).valid);   // in the plane: s_z = 0
}

TEST(sensors_fine_sun, EclipseThresholdInvalidatesTheReading) {
  const FineSunSensor sensor(FineSunSensorConfig{});  // threshold 0.99: out of the penumbra
  RandomStream noise(1, "fss");
  const FineSunReading r = sensor.Read(0, Eigen::Vector3d::UnitZ(), 0.98, noise);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.s_B, Eigen::Vector3d::Zero());
  EXPECT_TRUE(sensor.Read(0, Eigen::Vector3d::UnitZ(), 0.99, noise).valid);
}

TEST(sensors_fine_sun, BiasQuantisationAndNoiseOfTheAngles) {
  FineSunSensorConfig c;
  c.bias_rad = {0.001, -0.002};
  c.resolution_rad = 0.0005;
  const FineSunSensor biased(c);
  RandomStream noise(1, "fss");
  // α = 0.01234 + 0.001 = 0.01334 → 0.0135 (26.68 steps → 27); β = −0.00321 − 0.002 = −0.00521 → −0.0050.
  const Eigen::Vector3d s = Eigen::Vector3d(std::tan(0.01234), std::tan(-0.00321), 1.0).normalized();
  const FineSunReading r = biased.Read(0, s, 1.0, noise);
  EXPECT_NEAR(r.alpha_rad, 0.0135, 1e-15);
  EXPECT_NEAR(r.beta_rad, -0.0050, 1e-15);
  FineSunSensorConfig n;
  n.noise_rad = 0.001;
  const FineSunSensor noisy(n);
  constexpr int kN = 20000;
  double sum2 = 0.0;
  for (int k = 0; k < kN; ++k) {
    const double e = noisy.Read(0, Eigen::Vector3d::UnitZ(), 1.0, noise).alpha_rad;  // true α = 0
    sum2 += e * e;
  }
  EXPECT_NEAR(std::sqrt(sum2 / kN) / n.noise_rad, 1.0, 4.0 / std::sqrt(2.0 * kN));  // 4 standard errors of σ̂
}

TEST(sensors_fine_sun, ValidateNamesTheField) {
  FineSunSensorConfig c;
  EXPECT_NO_THROW(c.Validate());
  c.fov_half_angle_rad = 85.0 * kDegToRad;
  EXPECT_THROW(c.Validate(), InputError);
  c = FineSunSensorConfig{};
  c.bias_rad[1] = 0.02;
  EXPECT_EQ(magsim_test::InputErrorMessage([&] { c.Validate(); }), "bias_rad[1]: must be in [-0.01, 0.01] rad, got 0.02");
}

}  // namespace
}  // namespace magsim
