// Truth sources: hand-computed cross products; the limit definitions (never exceeded, direction kept,
// momentum never pushed beyond its limit) checked over 10⁴ random commands with a fixed seed.
#include "dynamics/actuators.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "dynamics/actuator_stage.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

constexpr int kTrials = 10000;
// Scaling by 1/ratio rounds once per component: the result may exceed the limit by 1 ulp.
constexpr double kTolLimitRelative = 4.0 * std::numeric_limits<double>::epsilon();

TEST(dynamics_actuators, UnlimitedPassesCommandsThroughAndComputesTorque) {
  // m = (2, 0, 0) A·m², B = (0, 3e-5, 0) T: m × B = (0, 0, 6e-5) N·m; τ_w = 1e-4 adds (0, 1e-4, 0).
  const ActuatorOutput out = ApplyActuators({2.0, 7.0, 0.0}, 1e-4, 0.0, {0.0, 3e-5, 0.0}, ActuatorLimits{});
  EXPECT_EQ(out.m_B_Am2, Eigen::Vector3d(2.0, 0.0, 0.0));  // the y command is dropped: no y rod
  EXPECT_EQ(out.tau_wheel_Nm, 1e-4);
  EXPECT_LT((out.T_mag_B_Nm - Eigen::Vector3d(0.0, 0.0, 6e-5)).norm(), 1e-20);
  EXPECT_LT((out.tau_B_Nm - Eigen::Vector3d(0.0, 1e-4, 6e-5)).norm(), 1e-20);
  EXPECT_FALSE(out.rod_saturated);
  EXPECT_FALSE(out.wheel_saturated);
}

TEST(dynamics_actuators, RodSaturationKeepsDirectionAndNeverExceedsLimit) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> dipole(-100.0, 100.0), field(-5e-5, 5e-5);
  ActuatorLimits limits;
  limits.max_rod_dipole_Am2 = {30.0, 30.0, 30.0};
  const double max_rod = 30.0;
  int saturated = 0;
  for (int i = 0; i < kTrials; ++i) {
    const Eigen::Vector3d m_cmd(dipole(rng), dipole(rng), dipole(rng));
    const Eigen::Vector3d B(field(rng), field(rng), field(rng));
    const ActuatorOutput out = ApplyActuators(m_cmd, 0.0, 0.0, B, limits);
    const double cap = max_rod * (1.0 + kTolLimitRelative);
    ASSERT_LE(std::fabs(out.m_B_Am2.x()), cap);
    ASSERT_LE(std::fabs(out.m_B_Am2.z()), cap);
    ASSERT_EQ(out.m_B_Am2.y(), 0.0);
    // Same direction in the (x, z) plane: 2-D cross product 0, dot product positive.
    const double cross = m_cmd.x() * out.m_B_Am2.z() - m_cmd.z() * out.m_B_Am2.x();
    ASSERT_NEAR(cross, 0.0, 1e-12 * std::hypot(m_cmd.x(), m_cmd.z()) * max_rod);
    ASSERT_GT(m_cmd.x() * out.m_B_Am2.x() + m_cmd.z() * out.m_B_Am2.z(), 0.0);
    const bool over = std::max(std::fabs(m_cmd.x()), std::fabs(m_cmd.z())) > max_rod;
    ASSERT_EQ(out.rod_saturated, over);
    if (over) {
      ++saturated;
      // The worst axis sits exactly at the limit.
      ASSERT_NEAR(std::max(std::fabs(out.m_B_Am2.x()), std::fabs(out.m_B_Am2.z())), max_rod, 1e-13);
    } else {
      ASSERT_EQ(out.m_B_Am2.x(), m_cmd.x());
      ASSERT_EQ(out.m_B_Am2.z(), m_cmd.z());
    }
    ASSERT_LT((out.T_mag_B_Nm - out.m_B_Am2.cross(B)).norm(), 1e-25);
  }
  EXPECT_GT(saturated, kTrials / 2);  // the sample really exercised the saturated branch
}

// Truth: the per-rod rule written out here (scale = 1 / max_i(|m_i| / limit_i) when that exceeds 1).
// With one limit for all rods ApplyActuators divides once, max_i|m_i| / limit; division by a positive
// number is monotonic under rounding, so both must give the same bits, saturated or not.
TEST(dynamics_actuators, OneLimitForAllRodsEqualsThePerRodRuleBitForBit) {
  std::mt19937_64 rng(161226);
  std::uniform_real_distribution<double> u(-60.0, 60.0);
  ActuatorLimits limits;
  limits.max_rod_dipole_Am2 = {30.0, 30.0, 30.0};
  limits.rod_axes = {true, true, true};
  const Eigen::Vector3d B(2e-5, -3e-5, 1e-5);
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Vector3d m(u(rng), u(rng), u(rng));
    double worst = 0.0;
    for (int a = 0; a < 3; ++a) worst = std::max(worst, std::fabs(m[a]) / 30.0);
    // The per-rod rule: one common scale, then the hard limit (the scale may round one ulp over).
    const Eigen::Vector3d expected =
        worst > 1.0 ? Eigen::Vector3d((m * (1.0 / worst)).cwiseMax(-30.0).cwiseMin(30.0)) : m;
    const ActuatorOutput out = ApplyActuators(m, 0.0, 0.0, B, limits);
    ASSERT_EQ(out.rod_saturated, worst > 1.0) << i;
    ASSERT_EQ(out.m_B_Am2.x(), expected.x()) << i;
    ASSERT_EQ(out.m_B_Am2.y(), expected.y()) << i;
    ASSERT_EQ(out.m_B_Am2.z(), expected.z()) << i;
  }
}

TEST(dynamics_actuators, WheelTorqueClippedToLimit) {
  ActuatorLimits limits;
  limits.max_wheel_torque_Nm = 0.01;
  ActuatorOutput out = ApplyActuators(Eigen::Vector3d::Zero(), 0.05, 0.0, Eigen::Vector3d::Zero(), limits);
  EXPECT_EQ(out.tau_wheel_Nm, 0.01);
  EXPECT_TRUE(out.wheel_saturated);
  out = ApplyActuators(Eigen::Vector3d::Zero(), -0.05, 0.0, Eigen::Vector3d::Zero(), limits);
  EXPECT_EQ(out.tau_wheel_Nm, -0.01);
  EXPECT_EQ(out.tau_B_Nm, Eigen::Vector3d(0.0, -0.01, 0.0));
  out = ApplyActuators(Eigen::Vector3d::Zero(), 0.005, 0.0, Eigen::Vector3d::Zero(), limits);
  EXPECT_EQ(out.tau_wheel_Nm, 0.005);
  EXPECT_FALSE(out.wheel_saturated);
}

TEST(dynamics_actuators, WheelMomentumLimitBlocksOnlyTheOutwardDirection) {
  // ḣ_w = −τ_w: at h_w = +max a negative τ_w would raise h_w further and is zeroed; a positive one
  // brings the wheel back and passes. Mirror image at −max.
  ActuatorLimits limits;
  limits.max_wheel_momentum_Nms = 1.0;
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  EXPECT_EQ(ApplyActuators(none, -0.01, 1.0, none, limits).tau_wheel_Nm, 0.0);
  EXPECT_TRUE(ApplyActuators(none, -0.01, 1.0, none, limits).wheel_saturated);
  EXPECT_EQ(ApplyActuators(none, -0.01, 1.5, none, limits).tau_wheel_Nm, 0.0);  // over the limit
  EXPECT_EQ(ApplyActuators(none, +0.01, 1.0, none, limits).tau_wheel_Nm, 0.01);
  EXPECT_EQ(ApplyActuators(none, +0.01, -1.0, none, limits).tau_wheel_Nm, 0.0);
  EXPECT_EQ(ApplyActuators(none, -0.01, -1.0, none, limits).tau_wheel_Nm, -0.01);
  EXPECT_EQ(ApplyActuators(none, -0.01, 0.99, none, limits).tau_wheel_Nm, -0.01);  // inside: free
  EXPECT_FALSE(ApplyActuators(none, -0.01, 0.99, none, limits).wheel_saturated);

  // Random property: the delivered τ_w never exceeds its limit nor points outward at the limit.
  limits.max_wheel_torque_Nm = 0.02;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> tau(-0.05, 0.05), h(-1.5, 1.5);
  for (int i = 0; i < kTrials; ++i) {
    const double h_w = h(rng);
    const double tau_w = ApplyActuators(none, tau(rng), h_w, none, limits).tau_wheel_Nm;
    ASSERT_LE(std::fabs(tau_w), limits.max_wheel_torque_Nm);
    if (h_w >= limits.max_wheel_momentum_Nms) {
      ASSERT_GE(tau_w, 0.0);
    }
    if (h_w <= -limits.max_wheel_momentum_Nms) {
      ASSERT_LE(tau_w, 0.0);
    }
  }
}

TEST(dynamics_actuators, CheckActuatorLimits) {
  EXPECT_NO_THROW(CheckActuatorLimits(ActuatorLimits{}));  // infinite = unlimited
  const auto with = [](auto change) {
    ActuatorLimits l;
    change(l);
    return l;
  };
  EXPECT_THROW(CheckActuatorLimits(with([](ActuatorLimits& l) { l.max_rod_dipole_Am2[2] = 0.0; })), InputError);
  EXPECT_THROW(CheckActuatorLimits(with([](ActuatorLimits& l) { l.max_wheel_torque_Nm = -1.0; })), InputError);
  EXPECT_THROW(CheckActuatorLimits(with([](ActuatorLimits& l) { l.max_wheel_momentum_Nms = std::nan(""); })), InputError);
  EXPECT_THROW(CheckActuatorLimits(with([](ActuatorLimits& l) { l.rod_duty_cycle = 0.0; })), InputError);
  EXPECT_THROW(CheckActuatorLimits(with([](ActuatorLimits& l) { l.rod_duty_cycle = 1.5; })), InputError);
  EXPECT_THROW(CheckActuatorLimits(with([](ActuatorLimits& l) { l.rod_resolution_Am2 = -1.0; })), InputError);
  EXPECT_THROW(CheckActuatorLimits(with([](ActuatorLimits& l) { l.rod_axes = {false, false, false}; })), InputError);
}

// Duty cycle (truth: the definition, on for the first duty·T_s of each period): the mean delivered
// dipole over a control period equals duty × the command, for periods of 1 and of 7 steps.
TEST(dynamics_actuators, DutyCycleMeanDipoleIsDutyTimesCommand) {
  const Eigen::Vector3d m_cmd(4.0, 0.0, -2.5), B(1e-5, 2e-5, -3e-5);
  for (const int steps : {1, 7}) {
    for (const double duty : {1.0, 0.8, 0.5, 0.3, 0.05}) {
      ActuatorLimits limits;
      limits.rod_duty_cycle = duty;
      const RodWheelActuators rods(limits, steps, 0.1);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int k = 0; k < steps; ++k) sum += rods.Apply({Eigen::Vector3d::Zero(), m_cmd, 0.0}, 0.0, B, k).m_B_Am2;
      EXPECT_LT((sum / steps - duty * m_cmd).norm(), 1e-14 * m_cmd.norm()) << steps << " steps, duty " << duty;
      EXPECT_EQ(rods.OffWhenSampling(), duty < 1.0);
    }
  }
}

// Rod axes, per-axis limits and quantization (truth: hand values).
TEST(dynamics_actuators, RodAxesLimitsAndResolution) {
  ActuatorLimits limits;
  limits.rod_axes = {true, true, false};
  limits.max_rod_dipole_Am2 = {10.0, 5.0, 10.0};
  limits.rod_resolution_Am2 = 0.5;
  // (8, 8, 3): z has no rod → 0; worst ratio max(8/10, 8/5) = 1.6 → (5, 5); quantized stays (5, 5).
  ActuatorOutput out = ApplyActuators({8.0, 8.0, 3.0}, 0.0, 0.0, Eigen::Vector3d(0, 0, 1e-5), limits);
  EXPECT_TRUE(out.rod_saturated);
  EXPECT_EQ(out.m_B_Am2, Eigen::Vector3d(5.0, 5.0, 0.0));
  // (1.3, −0.2, 0): no saturation; 1.3 → 1.5, −0.2 → 0 (nearest multiples of 0.5).
  out = ApplyActuators({1.3, -0.2, 0.0}, 0.0, 0.0, Eigen::Vector3d(0, 0, 1e-5), limits);
  EXPECT_FALSE(out.rod_saturated);
  EXPECT_DOUBLE_EQ(out.m_B_Am2.x(), 1.5);
  EXPECT_DOUBLE_EQ(out.m_B_Am2.y(), 0.0);
  // A limit that is not a multiple of the step: 4.9 rounds to 5.0 > 4.9 and steps back to 4.5.
  limits.max_rod_dipole_Am2 = {4.9, 5.0, 10.0};
  out = ApplyActuators({4.9, 0.0, 0.0}, 0.0, 0.0, Eigen::Vector3d(0, 0, 1e-5), limits);
  EXPECT_DOUBLE_EQ(out.m_B_Am2.x(), 4.5);
}

// The rod limit is hard (truth: the limit itself). A command whose scale 1/ratio rounds up would
// deliver one ulp over the limit; a search over commands near the limit finds such cases and every
// delivered |m_i| stays ≤ its limit, the direction kept to the last bits.
TEST(dynamics_actuators, ScaledRodDipolesNeverExceedTheLimitByAnUlp) {
  ActuatorLimits limits;
  limits.max_rod_dipole_Am2 = {30.0, 30.0, 30.0};
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> big(30.0, 300.0), any(-300.0, 300.0);
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Vector3d m_cmd(big(rng) * (i % 2 ? 1 : -1), 0.0, any(rng));
    const ActuatorOutput out = ApplyActuators(m_cmd, 0.0, 0.0, Eigen::Vector3d(0, 1e-5, 0), limits);
    ASSERT_LE(std::fabs(out.m_B_Am2.x()), 30.0) << m_cmd.transpose();
    ASSERT_LE(std::fabs(out.m_B_Am2.z()), 30.0) << m_cmd.transpose();
    ASSERT_NEAR(out.m_B_Am2.z() / out.m_B_Am2.x(), m_cmd.z() / m_cmd.x(), 1e-14 * std::fabs(m_cmd.z() / m_cmd.x()) + 1e-300);
  }
}

// The wheel's momentum limit is hard (truth: h after a step is h − τ_w·dt exactly for a held torque,
// the plant's ḣ_w = −τ_w): stepping the momentum with the delivered torque from inside the limit,
// a full torque that would cross it is cut to end the step at the limit, and it never goes beyond.
TEST(dynamics_actuators, WheelMomentumNeverCrossesItsLimitWithTheStepLookAhead) {
  ActuatorLimits limits;
  limits.max_wheel_momentum_Nms = 4.0;
  limits.max_wheel_torque_Nm = 0.1;
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  const double dt = 0.1;
  // 3.995 N·m·s with −0.1 N·m over 0.1 s would end at 4.005: cut to end at 4.
  ActuatorOutput out = ApplyActuators(none, -0.1, 3.995, none, limits, 1.0, dt);
  EXPECT_TRUE(out.wheel_saturated);
  EXPECT_NEAR(3.995 - out.tau_wheel_Nm * dt, 4.0, 1e-15);
  // Random walks in both directions never leave [−4, 4].
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> tau(-0.3, 0.3);
  double h = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double cmd = tau(rng) + (i / 20000 % 2 ? 0.05 : -0.05);  // drift pushes on the limits
    h -= ApplyActuators(none, cmd, h, none, limits, 1.0, dt).tau_wheel_Nm * dt;
    ASSERT_LE(std::fabs(h), 4.0 + 1e-15) << "step " << i;
  }
}

}  // namespace
}  // namespace magsim
