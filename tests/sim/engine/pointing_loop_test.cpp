// The large-angle quaternion law and the magnetic-only allocation in the closed loop. Truth sources:
//  - closed form: at small angles the loop with K = kJ, C = cJ and the ideal actuator obeys
//    θ̈ + c θ̇ + (k/2) θ = 0 on every axis (control/laws/quaternion_pd.hpp), θ = 2 q_RB,vec, whose
//    solution from θ(0), θ̇(0) is written out below; the run's own log gives q_IB and w_BI;
//  - an invariant: with equal per-axis K (K = k·1), no compensation and a target fixed in I,
//    V = ½ ω_eᵀ K⁻¹ J ω_e + 2 (1 − |q_e,4|) never increases (Wie §7.3; quaternion_pd.hpp case (1)),
//    from random attitudes and rates, evaluated from the logged truth;
//  - an invariant of the perpendicular allocation: m = B × T_c / |B|² is perpendicular to B and
//    m × B is T_c's part perpendicular to B, so no torque along the field and no wheel torque.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/engine/closed_loop.hpp"
#include "tests/support/loop_samples.hpp"

namespace magsim {
namespace {

using magsim_test::LoopSample;

const std::string kPaper = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

std::string Num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::vector<LoopSample> RunIdeal(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"loops=[{name: ideal, actuation: ideal}]", "controller.law=quaternion_pd",
                                  "quaternion_pd.target=inertial"};
  all.insert(all.end(), sets.begin(), sets.end());
  const ScenarioConfig c = LoadScenarioConfig(kPaper, all);
  std::vector<LoopSample> log;
  RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t, const LoopSample& s) { log.push_back(s); }));
  return log;
}

// The body's attitude relative to I at t = 0 as 3-2-1 angles in degrees, for a target near it.
Eigen::Vector3d InitialInertialAngles_deg(const std::vector<std::string>& sets) {
  std::vector<std::string> probe = sets;
  probe.push_back("duration_s=0.5");
  probe.push_back("quaternion_pd.inertial_attitude_deg=[0, 0, 0]");
  const LoopSample s0 = RunIdeal(probe).front();
  const EulerAngles321 a = Euler321From_R_BO(s0.q_IB.conjugate().toRotationMatrix());
  return Eigen::Vector3d(a.roll_rad, a.pitch_rad, a.yaw_rad) * kRadToDeg;
}

Eigen::Quaterniond TargetOf(const Eigen::Vector3d& angles_deg) {
  const Eigen::Vector3d a = angles_deg * kDegToRad;
  const Eigen::Matrix3d R_RI = R_BO_Nonlinear(EulerAngles321{a.x(), a.y(), a.z()});
  return Eigen::Quaterniond(Eigen::Matrix3d(R_RI.transpose()));
}

Eigen::Quaterniond ErrorOf(const Eigen::Quaterniond& q_IR, const Eigen::Quaterniond& q_IB) {
  Eigen::Quaterniond q = q_IR.conjugate() * q_IB;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

TEST(QuaternionPdLoop, SmallAngleResponseFollowsTheLinearisedSecondOrderOnEveryAxis) {
  // ω_n = √(k/2) = 0.1 rad/s, ζ = c/√(2k) = 0.7; step 0.1 s (ω_n T = 0.01, so the zero-order hold's
  // delay T/2 is small); 120 s = 8 time constants 1/(ζ ω_n).
  const double k = 0.02, c = 0.7 * std::sqrt(2.0 * k);
  const std::vector<std::string> base = {"step_s=0.1", "controller.control_period_s=0.1", "duration_s=120",
                                         "output.log_interval_s=0.1", "quaternion_pd.k_1_s2=" + Num(k),
                                         "quaternion_pd.c_1_s=" + Num(c)};
  const Eigen::Vector3d target_deg = InitialInertialAngles_deg(base) + Eigen::Vector3d(0.4, -0.3, 0.5);
  std::vector<std::string> sets = base;
  sets.push_back("quaternion_pd.inertial_attitude_deg=[" + Num(target_deg.x()) + ", " + Num(target_deg.y()) + ", " +
                 Num(target_deg.z()) + "]");
  const std::vector<LoopSample> log = RunIdeal(sets);
  ASSERT_GT(log.size(), 1000u);
  const Eigen::Quaterniond q_IR = TargetOf(target_deg);
  // θ(0) = 2 q_RB,vec; θ̇(0) = ω_e(0) = w_BI_B(0) (the target does not turn): the body starts
  // turning with the orbital frame at n, so both initial conditions are excited.
  const Eigen::Vector3d th0 = 2.0 * ErrorOf(q_IR, log.front().q_IB).vec();
  const Eigen::Vector3d thd0 = log.front().w_BI_B_rad_s;
  const double wn = std::sqrt(k / 2.0), zeta = c / std::sqrt(2.0 * k), wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double scale = th0.norm() + thd0.norm() / wn;
  double worst = 0.0;
  for (const LoopSample& s : log) {
    const double t = s.time_s;
    const Eigen::Vector3d closed =
        std::exp(-zeta * wn * t) * (th0 * std::cos(wd * t) + (thd0 + zeta * wn * th0) / wd * std::sin(wd * t));
    const Eigen::Vector3d sim = 2.0 * ErrorOf(q_IR, s.q_IB).vec();
    worst = std::max(worst, (sim - closed).norm() / scale);
  }
  // Measured 2.3e-3 of the initial error scale |θ0| + |θ̇0|/ω_n = 0.028 rad: the zero-order hold's
  // half-step delay (ω_n T/2 = 5e-3) and the second-order terms the linearisation drops.
  EXPECT_LT(worst, 5e-3) << "worst deviation / scale";
  EXPECT_LT((2.0 * ErrorOf(q_IR, log.back().q_IB).vec()).norm(), 1e-3 * scale);
}

TEST(QuaternionPdLoop, LyapunovFunctionNeverIncreasesFromRandomAttitudesWithTheIdealActuator) {
  // Equal per-axis gains (case (1) of quaternion_pd.hpp: V̇ = −ω_eᵀ K⁻¹ C ω_e ≤ 0 without compensation
  // for a target fixed in I), full paper inertia diag(30, 40, 20).
  const double K = 0.05, C = 1.0;
  const Eigen::Vector3d J(30.0, 40.0, 20.0);
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), pitch(-89.0, 89.0), rate(-1.0, 1.0);
  int rises = 0, runs = 0;
  double worst_rise = 0.0, final_max = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Vector3d target_deg(angle(rng), pitch(rng), angle(rng));
    const std::vector<std::string> sets = {
        "step_s=0.1", "controller.control_period_s=0.1", "duration_s=3000", "output.log_interval_s=1",
        "quaternion_pd.gains=per_axis", "quaternion_pd.K_Nm=[" + Num(K) + ", " + Num(K) + ", " + Num(K) + "]",
        "quaternion_pd.C_Nms_rad=[" + Num(C) + ", " + Num(C) + ", " + Num(C) + "]",
        "spacecraft.initial_attitude_deg=[" + Num(angle(rng)) + ", " + Num(pitch(rng)) + ", " + Num(angle(rng)) + "]",
        "spacecraft.initial_rate_deg_s=[" + Num(rate(rng)) + ", " + Num(rate(rng)) + ", " + Num(rate(rng)) + "]",
        "quaternion_pd.inertial_attitude_deg=[" + Num(target_deg.x()) + ", " + Num(target_deg.y()) + ", " +
            Num(target_deg.z()) + "]"};
    const std::vector<LoopSample> log = RunIdeal(sets);
    const Eigen::Quaterniond q_IR = TargetOf(target_deg);
    const auto V = [&](const LoopSample& s) {
      const Eigen::Quaterniond q = ErrorOf(q_IR, s.q_IB);
      return 0.5 * s.w_BI_B_rad_s.dot((J / K).asDiagonal() * s.w_BI_B_rad_s) + 2.0 * (1.0 - q.w());
    };
    const double V0 = V(log.front());
    double previous = V0;
    for (const LoopSample& s : log) {
      const double v = V(s);
      if (v > previous) {
        ++rises;
        worst_rise = std::max(worst_rise, (v - previous) / V0);
      }
      previous = v;
    }
    final_max = std::max(final_max, previous / V0);
    ++runs;
  }
  // Measured: where V "rises" between logged samples it does so by at most 2.3e-15 V0 (round-off,
  // once V has converged to ~1e-16 V0); every run ends at V < 1e-15 V0.
  EXPECT_LT(worst_rise, 1e-12) << rises << " rises over " << runs << " runs";
  EXPECT_LT(final_max, 1e-12);
}

TEST(PerpendicularAllocation, TheRodsNeverMakeTorqueAlongTheFieldAndTheWheelIsIdle) {
  // Three rods without limit (so the delivered dipole is the allocated one), the quaternion law to
  // nadir from 20° off, the IGRF loop allocating with its own model (= the truth here).
  const ScenarioConfig c = LoadScenarioConfig(
      kPaper, {"duration_s=2000", "output.log_interval_s=1", "controller.law=quaternion_pd", "allocation.method=perpendicular",
               "actuators.rods.axes=[x, y, z]", "spacecraft.initial_attitude_deg=[20, -10, 15]",
               "loops=[{name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}]"});
  std::vector<LoopSample> log;
  RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t, const LoopSample& s) { log.push_back(s); }));
  ASSERT_GT(log.size(), 1000u);
  double worst_along = 0.0, worst_perp = 0.0;
  for (std::size_t i = 0; i + 1 < log.size(); ++i) {  // the last row is the final instant (nothing applied)
    const LoopSample& s = log[i];
    EXPECT_EQ(s.tau_wheel_Nm, 0.0) << s.time_s;
    EXPECT_EQ(s.wheel_momentum_Nms, 0.0) << s.time_s;
    const Eigen::Vector3d b = s.B_true_B_T.normalized();
    worst_along = std::max(worst_along, std::fabs(s.T_applied_B_Nm.dot(b)) / s.T_applied_B_Nm.norm());
    // m × B equals the part of T_c perpendicular to B (model = truth, rods unlimited).
    const Eigen::Vector3d T_perp = s.T_commanded_B_Nm - b * b.dot(s.T_commanded_B_Nm);
    worst_perp = std::max(worst_perp, (s.m_B_Am2.cross(s.B_true_B_T) - T_perp).norm() / s.T_commanded_B_Nm.norm());
  }
  // Measured 1.6e-16 and 5.1e-16: round-off.
  EXPECT_LT(worst_along, 1e-12);
  EXPECT_LT(worst_perp, 1e-12);
}

// The shipped example's claim (configs/detumble_then_point.yaml, docs/flight_modes.md): after B-dot
// the quaternion law brings the full-model loop within the 1° tolerance for good within 15 orbits.
TEST(DetumbleThenPoint, TheFullModelLoopSettlesWithinFifteenOrbits) {
  const ScenarioConfig c = LoadScenarioConfig(std::string(MAGSIM_SOURCE_DIR) + "/configs/detumble_then_point.yaml",
                                              {"output.log_interval_s=0"});
  const RunSummary s = RunClosedLoop(c);
  const double orbit_s = 2.0 * kPi / 1.1067834463e-3;  // 500 km circular: n = √(μ/a³)
  for (const LoopMetrics& L : s.loops) {
    EXPECT_TRUE(std::isfinite(L.detumble_time_s)) << L.name;
    if (L.name == "igrf") {
      ASSERT_TRUE(std::isfinite(L.settle_time_s));
      EXPECT_LT(L.settle_time_s, 15.0 * orbit_s);
    }
  }
}

// A magnetorquer-only spacecraft (configs/cubesat_magnetic_only.yaml): the log and the summary never
// claim a wheel (nan cells, NaN metrics: the documented "no value"), the plant's wheel never moves,
// and after B-dot the rods alone bring the nadir axis (z_B) onto nadir. Truth: the invariant that
// nothing commands an absent wheel, and the documented accuracy claim (docs/control_laws.md).
TEST(MagnetorquerOnly, NoWheelValueIsWrittenAndTheNadirAxisIsHeldAfterDetumbling) {
  const ScenarioConfig c = LoadScenarioConfig(std::string(MAGSIM_SOURCE_DIR) + "/configs/cubesat_magnetic_only.yaml",
                                              {"loops=[{name: igrf, actuation: allocation, model: {model: IGRF13, kind: reference}}]"});
  std::vector<LoopSample> log;
  const RunSummary s = RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t, const LoopSample& x) { log.push_back(x); }));
  ASSERT_EQ(s.loops.size(), 1u);
  const LoopMetrics& L = s.loops[0];
  EXPECT_FALSE(L.has_wheel);
  EXPECT_TRUE(std::isnan(L.wheel_effort_Nms) && std::isnan(L.final_wheel_momentum_Nms) &&
              std::isnan(L.peak_wheel_momentum_Nms) && std::isnan(L.wheel_saturated_time_s));
  EXPECT_TRUE(std::isfinite(L.detumble_time_s));
  double worst_nadir_deg = 0.0;
  for (const LoopSample& x : log) {
    ASSERT_TRUE(std::isnan(x.tau_wheel_Nm) && std::isnan(x.wheel_momentum_Nms)) << x.time_s;
    if (x.time_s < 64800.0) continue;  // the last 6 h
    const double cos_nadir = std::cos(x.attitude_rad[0]) * std::cos(x.attitude_rad[1]);  // z_B · z_O
    worst_nadir_deg = std::max(worst_nadir_deg, std::acos(std::min(1.0, cos_nadir)) * kRadToDeg);
  }
  // Measured 0.0037°: with gravity gradient the only disturbance the nadir axis settles (see the
  // config's note on a residual dipole).
  EXPECT_LT(worst_nadir_deg, 0.01);
}

}  // namespace
}  // namespace magsim
