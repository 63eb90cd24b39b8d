// The gyro and sun-sensor stages (sensors/gyro_stage.hpp, sun_sensor_stage.hpp) against their models
// with a stream of the same (seed, name). Truth values: the models themselves (tested in
// gyro_test.cpp and sun_sensor_test.cpp) fed the same inputs — an independent call path — and, for
// the gyro's mean rate, the closed form of a constant-rate rotation (φ = ω Δt exactly).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/constants.hpp"
#include "core/rotation_vector.hpp"
#include "sensors/gyro_stage.hpp"
#include "sensors/sun_sensor_stage.hpp"

namespace magsim {
namespace {

// A body turning at a constant rate w about a fixed axis (body axes): q_IB(t) = exp(w t / 2).
struct Spinning {
  Eigen::Vector3d w{0.01, -0.02, 0.015};  // [rad/s]
  Eigen::Vector3d attitude{Eigen::Vector3d::Zero()}, w_OI_O{Eigen::Vector3d::Zero()}, B{1e-5, 0, 0}, m_on{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d R_OI{Eigen::Matrix3d::Identity()};
  Eigen::Matrix3d R_BI, R_BO;
  Eigen::Vector3d sun_B;
  void At(double t_s, const Eigen::Vector3d& sun_I) {
    R_BI = QuaternionFromRotationVector(w * t_s).conjugate().toRotationMatrix();
    R_BO = R_BI;
    sun_B = R_BI * sun_I;
  }
  TruthSample Sample(double t_s, double nu) const {
    return {attitude, R_BI, R_OI, R_BO, w, w_OI_O, B, 0.0, m_on, t_s, sun_B, nu};
  }
};

TEST(SensorStages, GyroStageReadsTheModelAtTheMeanRateAndHoldsBetweenSamples) {
  GyroStageConfig c;
  c.arw_deg_per_sqrt_h = 0.3;
  c.rrw_deg_per_h_1p5 = 5.0;
  c.initial_bias_deg_h = {10, -20, 5};
  c.sample_period_s = 1.0;            // every second control sample of 0.5 s
  GyroStage stage(c, 1.0, 11);
  Gyro model(c.Model(1.0));
  RandomStream stream(11, "gyro");
  Spinning s;
  Measurement m;
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.5 * k;
    s.At(t, Eigen::Vector3d::UnitX());
    m.w_BI_B_rad_s = s.w;  // what the suite writes before the stage (the truth)
    stage.Sample(s.Sample(t, 1.0), m);
    if (k % 2 == 0) {
      // Constant rate: the mean rate over the interval is w (to round-off of the rotation vector).
      const GyroReading expected = model.Sample(t, s.w, stream);
      EXPECT_LT((m.w_BI_B_rad_s - expected.w_B_rad_s).norm(), 1e-15) << t;
      EXPECT_LT((stage.true_bias_rad_s() - model.bias_rad_s()).norm(), 1e-18) << t;
      last = m.w_BI_B_rad_s;
    } else {
      EXPECT_EQ(m.w_BI_B_rad_s, last) << t;  // between gyro samples the last reading is held
      EXPECT_NE(m.w_BI_B_rad_s, s.w) << t;   // (noisy and biased: not the truth)
    }
  }
}

TEST(SensorStages, CoarseSunStageReadsTheModelAndIsInvalidInEclipse) {
  SunSensorStageConfig c;
  c.noise_fraction = 0.01;
  SunSensorStage stage(c, 0.5, 5);
  const CoarseSunSensor model(c.Coarse(0.5));
  RandomStream stream(5, "sun_sensor");
  Spinning s;
  const Eigen::Vector3d sun_I = Eigen::Vector3d(1, 1, 1).normalized();  // three faces lit
  Measurement m;
  for (int k = 0; k < 6; ++k) {
    const double t = 0.5 * k;
    const double nu = k < 3 ? 1.0 : 0.0;  // eclipse from the fourth sample on
    s.At(t, sun_I);
    stage.Sample(s.Sample(t, nu), m);
    const CoarseSunReading r = model.Read(t, s.sun_B, nu, stream);
    EXPECT_TRUE(m.sun_new);
    EXPECT_EQ(m.sun_valid, r.valid);
    EXPECT_EQ(m.sun_B, r.s_B);
    EXPECT_EQ(m.sun_valid, k < 3) << t;
  }
}

TEST(SensorStages, FineSunStageReadsTheModel) {
  SunSensorStageConfig c;
  c.type = SunSensorType::kFine;
  c.noise_rad = 0.01 * kDegToRad;
  SunSensorStage stage(c, 0.5, 9);
  const FineSunSensor model(c.Fine(0.5));
  RandomStream stream(9, "sun_sensor");
  Spinning s;
  s.At(0.0, Eigen::Vector3d(0.2, -0.1, 1.0).normalized());  // near the boresight +z
  Measurement m;
  stage.Sample(s.Sample(0.0, 1.0), m);
  const FineSunReading r = model.Read(0.0, s.sun_B, 1.0, stream);
  EXPECT_TRUE(m.sun_valid);
  EXPECT_EQ(m.sun_B, r.s_B);
}

}  // namespace
}  // namespace magsim
