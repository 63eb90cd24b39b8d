// One test per engine stage of a loop (sim/engine/loop.hpp), each against an independent truth:
// the ideal sensors and the ideal estimate are the truth bit for bit; a configured magnetometer
// stage is the sensor model itself; the onboard field is the model rotated with the estimate or the
// reading; the allocation stage of an ideal loop commands nothing; the disturbance stages sum to the
// direct formulas; the registries' names are what the configuration accepts; and a log row decodes
// back to the signals it was recorded from (the declared columns are an exact inverse pair).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "control/allocation/allocator.hpp"
#include "control/allocation/identity_allocator.hpp"
#include "control/laws/law_registry.hpp"
#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "core/random_stream.hpp"
#include "dynamics/disturbances/disturbance.hpp"
#include "dynamics/disturbances/gravity_gradient.hpp"
#include "estimation/attitude_estimator.hpp"
#include "sensors/magnetometer.hpp"
#include "sensors/sensor_suite.hpp"
#include "sim/engine/loop.hpp"
#include "tests/support/loop_samples.hpp"

namespace magsim {
namespace {

struct TruthFixture {
  Eigen::Vector3d attitude{0.1, -0.2, 0.3};
  Eigen::Matrix3d R_OI{Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.5, 1.0).normalized()).toRotationMatrix()};
  Eigen::Matrix3d R_BO{R_BO_Nonlinear({0.1, -0.2, 0.3})};
  Eigen::Matrix3d R_BI{R_BO * R_OI};
  Eigen::Vector3d w{1e-3, -2e-3, 5e-4};
  Eigen::Vector3d w_OI_O{0.0, -1.1e-3, 0.0};
  Eigen::Vector3d B{2.1e-5, -0.7e-5, 3.3e-5};
  Eigen::Vector3d m_on{1.0, 0.0, -2.0};
  TruthSample Sample() const { return {attitude, R_BI, R_OI, R_BO, w, w_OI_O, B, 0.25, m_on}; }
};

TEST(EngineStages, IdealSensorsAndEstimateAreTheTruthBitForBit) {
  const TruthFixture t;
  SensorSuite sensors(SensorsConfig{}, 7, 0.5);
  Measurement m;
  sensors.Sample(t.Sample(), m);
  IdealAttitude(t.Sample(), m);
  EXPECT_EQ(m.b_meas_B_T, t.B);
  EXPECT_EQ(m.w_BI_B_rad_s, t.w);
  EXPECT_EQ(m.wheel_momentum_Nms, 0.25);
  EXPECT_EQ(m.attitude_est_rad, t.attitude);
  EXPECT_EQ(m.R_BI_est, t.R_BI);
  // The rate relative to O: w_BI − R_BO w_OI_O (docs/conventions.md "Frames").
  EXPECT_EQ(m.w_BO_B_rad_s, Eigen::Vector3d(t.w - t.R_BO * t.w_OI_O));
  // The registries build nothing for ideal sensors and exact attitude knowledge.
  for (const SensorEntry& e : kSensors) EXPECT_EQ(e.make(SensorsConfig{}, 7, 0.5), nullptr) << e.name;
  const SensorsConfig ideal;
  const Eigen::Vector3d B_I(1, 0, 0);
  const EstimatorContext context{ideal, 7, 0.5, &B_I, true, nullptr, Eigen::Quaterniond::Identity()};
  for (const EstimatorEntry& e : kEstimators) EXPECT_EQ(e.make(context), nullptr) << e.name;
}

TEST(EngineStages, AConfiguredMagnetometerStageReadsLikeTheModelWithItsOwnStream) {
  const TruthFixture t;
  SensorsConfig c;
  c.magnetometer.noise_T = 50e-9;
  c.magnetometer.bias_T = {10e-9, 0, -5e-9};
  c.magnetometer.rod_coupling_T_per_Am2 = {2e-9, 0, 0, 0, 3e-9, 0, 0, 0, 4e-9};
  SensorSuite sensors(c, 42, 0.5);
  Measurement m;
  sensors.Sample(t.Sample(), m);
  // Independent: the sensor model with a stream of the same (seed, name).
  RandomStream stream(42, "magnetometer");
  EXPECT_EQ(m.b_meas_B_T, Magnetometer(c.magnetometer).Read(t.B, t.m_on, stream));
  EXPECT_EQ(m.w_BI_B_rad_s, t.w);  // the other sensors stay ideal
}

TEST(EngineStages, TruthPlusNoiseEstimatorPerturbsTheAnglesOnly) {
  const TruthFixture t;
  SensorsConfig c;
  c.attitude.noise_rad = 0.01 * kDegToRad;
  const Eigen::Vector3d B_I(1, 0, 0);
  const auto estimator = kEstimators[0].make({c, 3, 0.5, &B_I, true, nullptr, Eigen::Quaterniond::Identity()});
  ASSERT_NE(estimator, nullptr);
  Measurement m;
  m.w_BI_B_rad_s = t.w;
  estimator->Estimate(t.Sample(), m);
  RandomStream stream(3, "attitude");
  const AttitudeEstimate expected = AttitudeKnowledge(c.attitude).Estimate(t.attitude, t.R_OI, t.R_BI, stream);
  EXPECT_EQ(m.attitude_est_rad, expected.angles_rad);
  EXPECT_EQ(m.R_BI_est, expected.R_BI);
  EXPECT_NE(m.attitude_est_rad, t.attitude);
  EXPECT_EQ(m.w_BO_B_rad_s, Eigen::Vector3d(t.w - t.R_BO * t.w_OI_O));  // rates from the true attitude
}

// A loop's Sample with a stub law and allocator records what each stage hands on.
class RecordingLaw final : public ControlLaw {
 public:
  LawOutput Sample(const Measurement& m, const Eigen::Vector3d& command, double) override {
    seen = m;
    LawOutput out;
    out.T_c_B_Nm = command * 1e-3;
    return out;
  }
  void Restart(const Measurement&) override {}
  Measurement seen;
};

TEST(EngineStages, TheOnboardFieldIsTheModelRotatedWithTheEstimateOrTheReading) {
  const TruthFixture t;
  const Eigen::Vector3d B_model_I(1e-5, 2e-5, -3e-5);
  for (const OnboardField field : {OnboardField::kModel, OnboardField::kMagnetometer, OnboardField::kNone}) {
    Loop L;
    L.sensors = std::make_unique<SensorSuite>(SensorsConfig{}, 0, 0.5);
    auto law = std::make_unique<RecordingLaw>();
    RecordingLaw& recorder = *law;
    L.law = std::move(law);
    L.allocator = std::make_unique<IdentityAllocator>();
    L.field = field;
    L.B_model_I = &B_model_I;
    L.measurement.B_used_B_T = Eigen::Vector3d::Constant(std::nan(""));
    L.Sample(t.Sample(), Eigen::Vector3d(1, 2, 3), 0.0);
    if (field == OnboardField::kModel) {
      EXPECT_EQ(recorder.seen.B_used_B_T, Eigen::Vector3d(t.R_BI * B_model_I));
    } else if (field == OnboardField::kMagnetometer) {
      EXPECT_EQ(recorder.seen.B_used_B_T, t.B);
    } else {
      EXPECT_TRUE(recorder.seen.B_used_B_T.array().isNaN().all());
    }
    // The ideal loop's allocation commands no dipole and no wheel torque of its own.
    EXPECT_EQ(L.allocation.m_B_Am2, Eigen::Vector3d::Zero());
    EXPECT_EQ(L.allocation.tau_wheel_Nm, 0.0);
  }
}

TEST(EngineStages, DisturbanceStagesSumToTheDirectFormulas) {
  const TruthFixture t;
  DisturbanceConfig c;
  c.gravity_gradient = true;
  c.residual_dipole_Am2 = {0.1, -0.2, 0.05};
  const Eigen::Matrix3d J = Eigen::Vector3d(30, 40, 20).asDiagonal();
  const Eigen::Vector3d r_I(6878137.0, 1000.0, -2000.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int built = 0;
  for (const DisturbanceEntry& d : kDisturbances) {
    const auto stage = d.make({c, J, {}, {}});
    if (!stage) continue;
    sum += stage->Torque_B_Nm({t.R_BI, r_I, t.B});
    ++built;
  }
  EXPECT_EQ(built, 2);
  const Eigen::Vector3d expected =
      GravityGradientTorque_B_Nm(J, t.R_BI * r_I) + Eigen::Vector3d(0.1, -0.2, 0.05).cross(t.B);
  EXPECT_LE((sum - expected).norm(), 1e-15 * expected.norm());
  for (const DisturbanceEntry& d : kDisturbances) EXPECT_EQ(d.make({DisturbanceConfig{}, J, {}, {}}), nullptr) << d.name;
}

TEST(EngineStages, RegistryNamesAreTheConfigurationWords) {
  std::vector<std::string> allocation, laws;
  for (const AllocationMethod& m : kAllocationMethods) allocation.emplace_back(m.name);
  for (const ControlLawEntry& l : kControlLaws) laws.emplace_back(l.name);
  EXPECT_EQ(allocation, (std::vector<std::string>{"eq24", "least_squares", "cross_product", "perpendicular"}));
  EXPECT_EQ(laws, (std::vector<std::string>{"bdot", "pd", "quaternion_pd", "spin_up", "momentum_bias"}));
  EXPECT_EQ(LawNamed("spin_up").role, LawRole::kDetumble);       // B-dot alongside, no unloading
  EXPECT_EQ(LawNamed("momentum_bias").role, LawRole::kPointing);
  EXPECT_EQ(LawNamed("quaternion_pd").role, LawRole::kPointing);
  EXPECT_EQ(LawNamed("bdot").role, LawRole::kDetumble);
  EXPECT_EQ(LawNamed("pd").role, LawRole::kPointing);
}

// Record() fills the declared slots; decoding them gives back every signal (round trip of the
// loop-log layout, with and without the sensor and mode columns).
TEST(EngineStages, ALogRowDecodesBackToTheSignalsItWasRecordedFrom) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto v3 = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  for (const bool sensors : {false, true}) {
    for (const bool modes : {false, true}) {
      LogLayout layout;
      const LoopColumns c = DeclareLoopColumns(layout, sensors, modes ? std::vector<std::string>{"a", "b"} : std::vector<std::string>{});
      EXPECT_EQ(layout.numeric().size(), 23u + (sensors ? 8u : 0u) + 7u);
      Loop L;
      L.body.q_IB = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
      L.body.w_BI_B_rad_s = v3();
      L.body.wheel_momentum_Nms = u(rng);
      L.law_output.T_c_B_Nm = v3();
      L.measurement.B_used_B_T = v3();
      L.measurement.b_meas_B_T = v3();
      L.measurement.attitude_est_rad = v3();
      ActuatorOutput out{v3(), u(rng), v3(), v3(), false, false, 0.5};
      const Eigen::Vector3d attitude = v3(), B_true = v3(), w_BO_B = v3();
      std::vector<double> row(layout.width());
      L.Record(c, 12.5, attitude, B_true, w_BO_B, &out, row.data());
      const magsim_test::LoopSample s = magsim_test::DecodeRow(c, LogRow(row.data(), row.size()));
      EXPECT_EQ(s.time_s, 12.5);
      EXPECT_EQ(Eigen::Vector3d(s.attitude_rad[0], s.attitude_rad[1], s.attitude_rad[2]), attitude);
      EXPECT_EQ(s.w_BI_B_rad_s, L.body.w_BI_B_rad_s);
      EXPECT_EQ(s.T_commanded_B_Nm, L.law_output.T_c_B_Nm);
      EXPECT_EQ(s.T_applied_B_Nm, out.tau_B_Nm);
      EXPECT_EQ(s.m_B_Am2.x(), out.m_B_Am2.x());
      EXPECT_EQ(s.m_B_Am2.z(), out.m_B_Am2.z());
      EXPECT_EQ(s.tau_wheel_Nm, out.tau_wheel_Nm);
      EXPECT_EQ(s.wheel_momentum_Nms, L.body.wheel_momentum_Nms);
      EXPECT_EQ(s.B_model_B_T, L.measurement.B_used_B_T);
      EXPECT_EQ(s.B_true_B_T, B_true);
      EXPECT_EQ(s.q_IB.coeffs(), L.body.q_IB.coeffs());  // the same four numbers (not only up to sign)
      EXPECT_EQ(s.w_BO_B_rad_s, w_BO_B);
      if (sensors) {
        EXPECT_EQ(s.m_y_B_Am2, out.m_B_Am2.y());
        EXPECT_EQ(s.b_meas_B_T, L.measurement.b_meas_B_T);
        EXPECT_EQ(s.attitude_est_rad, L.measurement.attitude_est_rad);
        EXPECT_EQ(s.rod_on_fraction, 0.5);
      }
      // Units of the written columns: degrees, °/s and nT where the names say so.
      EXPECT_DOUBLE_EQ(layout.numeric()[layout.Find("roll_deg")].scale, kRadToDeg);
      EXPECT_DOUBLE_EQ(layout.numeric()[layout.Find("Btrue_x_nT")].scale, 1e9);
      EXPECT_DOUBLE_EQ(layout.numeric()[layout.Find("w_BO_z_deg_s")].scale, kRadToDeg);
      EXPECT_DOUBLE_EQ(layout.numeric()[layout.Find("q_IB_w")].scale, 1.0);
      // The new columns follow every older one (old logs keep their column positions).
      EXPECT_EQ(layout.Find("q_IB_w"), 23u + (sensors ? 8u : 0u));
      EXPECT_EQ(layout.has_text(), modes);
    }
  }
}

}  // namespace
}  // namespace magsim
