// Truth sources:
//  - invariants of classic B-dot in a field fixed in inertial space (a test-only uniform field, with
//    the project's RK4 rigid body): ḃ = −w × b, so m = k w × b and the torque does work
//    (m × b)·w = −k |w × b|² ≤ 0: the rotational kinetic energy falls at every step (to round-off),
//    and the inertial angular momentum along the field, which m × b ⊥ b cannot change, is conserved;
//  - the law's own definitions evaluated by hand for a two-sample history;
//  - properties over 10⁴ random readings (fixed seed): bang-bang sits at ±m_max on every axis with a
//    rod, the limited classic/normalized commands keep the unlimited command's direction, never
//    exceed a limit, and are 0 on axes without a rod.
#include "control/laws/bdot.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "dynamics/rigid_body.hpp"

namespace magsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

RodSet ThreeRods(double max_Am2) {
  RodSet r;
  r.present = {true, true, true};
  r.max_dipole_Am2 = Eigen::Vector3d::Constant(max_Am2);
  return r;
}

TEST(control_bdot, FirstSampleCommandsZero) {
  const BdotParameters p{BdotVariant::kClassic, 1e5, 0.5};
  const BdotOutput out = BdotCommand(p, Eigen::Vector3d(2e-5, -1e-5, 3e-5), BdotState{}, ThreeRods(kInf));
  EXPECT_EQ(out.m_B_Am2, Eigen::Vector3d::Zero());
  EXPECT_TRUE(out.next.has_previous);
  EXPECT_EQ(out.next.previous_b_B_T, Eigen::Vector3d(2e-5, -1e-5, 3e-5));
}

TEST(control_bdot, ClassicAndNormalizedByHand) {
  // b_{k−1} = (0, 0, 30) µT, b_k = (0.3, 0, 30) µT, T_s = 0.5 s.
  const Eigen::Vector3d b0(0.0, 0.0, 30e-6), b1(0.3e-6, 0.0, 30e-6);
  const BdotState s{b0, true};
  // classic, k = 1e5 A·m²·s/T: m_x = −1e5 · 0.3e-6 / 0.5 = −0.06 A·m².
  const BdotOutput c = BdotCommand({BdotVariant::kClassic, 1e5, 0.5}, b1, s, ThreeRods(kInf));
  EXPECT_NEAR(c.m_B_Am2.x(), -0.06, 1e-15);
  EXPECT_EQ(c.m_B_Am2.y(), 0.0);
  EXPECT_EQ(c.m_B_Am2.z(), 0.0);
  // normalized, k = 1e-3 N·m·s: |b1| = 30.0015 µT, u1 − u0 = (0.0099995, 0, −0.0000500) (0.01 rad
  // tilt: u1 = (sin a, 0, cos a), a = atan(0.01)); m = −(1e-3/|b1|)(u1 − u0)/0.5.
  const double a = std::atan(0.01), b1n = std::hypot(0.3e-6, 30e-6);
  const BdotOutput n = BdotCommand({BdotVariant::kNormalized, 1e-3, 0.5}, b1, s, ThreeRods(kInf));
  EXPECT_NEAR(n.m_B_Am2.x(), -(1e-3 / b1n) * std::sin(a) / 0.5, 1e-12);
  EXPECT_NEAR(n.m_B_Am2.z(), -(1e-3 / b1n) * (std::cos(a) - 1.0) / 0.5, 1e-12);
  // bang-bang: ḃ = (+, 0, 0) → m = (−m_max, 0, 0).
  const BdotOutput bb = BdotCommand({BdotVariant::kBangBang, 0.0, 0.5}, b1, s, ThreeRods(0.2));
  EXPECT_EQ(bb.m_B_Am2, Eigen::Vector3d(-0.2, 0.0, 0.0));
}

TEST(control_bdot, BangBangAtLimitsAndOthersKeepDirection) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-50e-6, 50e-6), lim(0.05, 2.0);
  for (int trial = 0; trial < 10000; ++trial) {
    RodSet rods;
    rods.present = {true, trial % 3 != 0, true};  // a third of the trials without the y rod
    rods.max_dipole_Am2 = Eigen::Vector3d(lim(rng), lim(rng), lim(rng));
    const Eigen::Vector3d b0(u(rng), u(rng), u(rng)), b1(u(rng), u(rng), u(rng));
    const BdotState s{b0, true};
    const BdotOutput bb = BdotCommand({BdotVariant::kBangBang, 0.0, 0.5}, b1, s, rods);
    for (int i = 0; i < 3; ++i) {
      if (!rods.present[i]) {
        EXPECT_EQ(bb.m_B_Am2[i], 0.0);
      } else {
        // Exactly ±m_max, opposite to ḃ_i (random components are never exactly equal).
        EXPECT_EQ(bb.m_B_Am2[i], b1[i] > b0[i] ? -rods.max_dipole_Am2[i] : rods.max_dipole_Am2[i]);
      }
    }
    for (BdotVariant v : {BdotVariant::kClassic, BdotVariant::kNormalized}) {
      const double gain = v == BdotVariant::kClassic ? 1e6 : 1.0;  // large: most trials saturate
      const BdotParameters p{v, gain, 0.5};
      const Eigen::Vector3d limited = BdotCommand(p, b1, s, rods).m_B_Am2;
      RodSet unlimited = rods;
      unlimited.max_dipole_Am2 = Eigen::Vector3d::Constant(kInf);
      const Eigen::Vector3d raw = BdotCommand(p, b1, s, unlimited).m_B_Am2;
      double worst = 0.0;
      for (int i = 0; i < 3; ++i) {
        if (!rods.present[i]) {
          EXPECT_EQ(limited[i], 0.0);
        }
        EXPECT_LE(std::fabs(limited[i]), rods.max_dipole_Am2[i] * (1.0 + 1e-15));
        if (rods.present[i]) worst = std::max(worst, std::fabs(limited[i]) / rods.max_dipole_Am2[i]);
      }
      // Same direction: parallel (cross ≈ 0 relative) and not reversed; saturated → one axis at its limit.
      EXPECT_LE(limited.cross(raw).norm(), 1e-14 * limited.norm() * raw.norm());
      EXPECT_GT(limited.dot(raw), 0.0);
      if (raw != limited) {
        EXPECT_NEAR(worst, 1.0, 1e-15);
      }
    }
  }
}

struct UniformFieldRun {
  double worst_energy_rise;    ///< largest single-step increase of E, relative to E0
  double final_energy_ratio;   ///< E(end) / E0
  double momentum_drift;       ///< |H·b̂ − H0·b̂| / |H0| at the end
};

// Classic B-dot (rods on all axes, unlimited) for 400 s at step dt, with the plant's zero-order hold:
// the dipole and the torque m × b(t_k) are held in body axes over the step, as in the closed loop.
UniformFieldRun RunUniformField(double dt) {
  // A 3U-CubeSat-like body (principal moments 0.03, 0.035, 0.008 kg·m² rotated off the axes so the
  // products of inertia are nonzero). B_I ≈ 40 µT fixed in I.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3d J = R * Eigen::Vector3d(0.03, 0.035, 0.008).asDiagonal() * R.transpose();
  const RigidBodyPlant plant(J);
  const Eigen::Vector3d B_I(20e-6, -10e-6, 33e-6);
  const Eigen::Vector3d b_hat_I = B_I.normalized();
  // Gain: decay time J/(k|B|²) ≈ 0.03 / (1e4 · 1.6e-9) ≈ 1900 s, so 400 s removes a good part.
  const BdotParameters p{BdotVariant::kClassic, 1e4, dt};
  RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(0.8, -0.2, 0.5, 0.1).normalized();
  s.w_BI_B_rad_s = Eigen::Vector3d(0.1, -0.08, 0.12);  // |w| = 0.17 rad/s ≈ 10 °/s
  BdotState law;
  const double E0 = plant.KineticEnergy_J(s);
  const Eigen::Vector3d H0 = plant.AngularMomentum_I_Nms(s);
  double E_prev = E0, worst_rise = 0.0;
  const long long steps = std::llround(400.0 / dt);
  for (long long k = 0; k < steps; ++k) {
    const Eigen::Vector3d b_B = s.q_IB.conjugate() * B_I;
    const BdotOutput out = BdotCommand(p, b_B, law, ThreeRods(kInf));
    law = out.next;
    s = plant.Step(s, out.m_B_Am2.cross(b_B), 0.0, dt);
    const double E = plant.KineticEnergy_J(s);
    worst_rise = std::max(worst_rise, (E - E_prev) / E0);
    E_prev = E;
  }
  const double drift = std::fabs((plant.AngularMomentum_I_Nms(s) - H0).dot(b_hat_I)) / H0.norm();
  return {worst_rise, E_prev / E0, drift};
}

TEST(control_bdot, ClassicInUniformInertialFieldDissipatesEnergyAndKeepsMomentumAlongField) {
  // Step small against the rotation: 0.17 rad/s · 0.02 s = 0.0035 rad per step.
  const UniformFieldRun coarse = RunUniformField(0.02);
  const UniformFieldRun fine = RunUniformField(0.01);
  for (const UniformFieldRun& r : {coarse, fine}) {
    // E falls at every step: no rise above round-off (≈ 1e-16 E0 per step; 1e-13 allowed).
    EXPECT_LE(r.worst_energy_rise, 1e-13);
    EXPECT_LT(r.final_energy_ratio, 0.8);  // and it fell substantially
  }
  // m × b(t_k) ⊥ b(t_k) exactly; the only change of H·b̂ comes from holding that torque in body axes
  // while the body turns, an error of the zero-order hold that vanishes with the step. Measured:
  // 1.2e-7 of |H0| at 0.02 s, 2.9e-8 at 0.01 s (×4.0: second order); E ends at 0.652 E0 with no
  // step rising at all. It must stay small and fall at least like dt² (×4 per halved step; ×3.5
  // allowed for the round-off floor).
  EXPECT_LT(coarse.momentum_drift, 1e-6);
  EXPECT_GT(coarse.momentum_drift / fine.momentum_drift, 3.5)
      << coarse.momentum_drift << " vs " << fine.momentum_drift;
}

}  // namespace
}  // namespace magsim
