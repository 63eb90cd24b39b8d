// The quaternion feedback law of control/laws/quaternion_pd.hpp, closed around the rigid-body plant
// (dynamics/rigid_body.hpp) with an ideal actuator (the demand applied as external torque, evaluated
// at every RK4 stage: laws_test_support.hpp).
// Truth sources: the 3-2-1 angle definition (core/attitude.hpp) for the error's small-angle meaning;
// the linearised closed loop θ̈ + c θ̇ + (k/2) θ = 0 (derived in the header) for natural frequency
// and damping; the Lyapunov function's monotonicity (an invariant of the continuous closed loop) and
// convergence for 10³ random attitudes and rates; the eigen-axis property of the compensated law
// (a rest-to-rest rotation stays on its axis); the definition of the orbital target for the offset.
#include "control/laws/quaternion_pd.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/laws/attitude_targets.hpp"
#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "dynamics/rigid_body.hpp"
#include "laws_test_support.hpp"
#include "orbits/orbit.hpp"

namespace magsim {
namespace {

using laws_test::Actuation;
using laws_test::ContinuousStep;

// The paper's principal moments in rotated axes: every product of inertia nonzero.
Eigen::Matrix3d FullInertia_kgm2() {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return R * Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal() * R.transpose();
}

std::string Format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

Eigen::Quaterniond RandomAttitude(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();  // uniform on SO(3)
}

TEST(control_laws_quaternion_pd, SmallErrorVectorIsTheEuler321AnglesOfBRelativeToR) {
  const OrbitalTarget target(OrbitalTargetConfig{});
  OrbitalFrame frame;
  frame.R_OI = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -1, 2).normalized()).toRotationMatrix();
  const QuaternionPdLaw law(QuaternionPdConfig{}, Eigen::Vector3d(30, 40, 20).asDiagonal());
  const EulerAngles321 e{2e-4, -1e-4, 3e-4};
  QuaternionPdInput in;
  in.reference = target.At(frame);
  const Eigen::Quaterniond q_OB(Eigen::Matrix3d(R_BO_Nonlinear(e).transpose()));
  in.q_IB = in.reference.q_IR * q_OB;
  const QuaternionPdOutput out = law.Evaluate(in);
  // 2 q_vec = (φ, θ, ψ) + O(angle²) ≈ 1e-7.
  EXPECT_LT((2.0 * out.q_RB.vec() - Eigen::Vector3d(e.roll_rad, e.pitch_rad, e.yaw_rad)).norm(), 2e-7);
  EXPECT_NEAR(out.error_angle_rad, Eigen::Vector3d(e.roll_rad, e.pitch_rad, e.yaw_rad).norm(), 2e-7);
  // Restoring: the torque opposes the error on every axis (K = k J with a diagonal J).
  for (int i = 0; i < 3; ++i) EXPECT_LT(out.T_c_B_Nm[i] * out.q_RB.vec()[i], 0.0);
}

TEST(control_laws_quaternion_pd, ShorterRotationIsChosenWhateverTheSignOfQ) {
  const QuaternionPdLaw law(QuaternionPdConfig{}, Eigen::Vector3d(30, 40, 20).asDiagonal());
  QuaternionPdInput in;
  in.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  const QuaternionPdOutput a = law.Evaluate(in);
  in.q_IB = Eigen::Quaterniond(-in.q_IB.w(), -in.q_IB.x(), -in.q_IB.y(), -in.q_IB.z());
  const QuaternionPdOutput b = law.Evaluate(in);
  EXPECT_EQ(a.T_c_B_Nm, b.T_c_B_Nm);
  EXPECT_NEAR(a.error_angle_rad, 0.5, 1e-15);
  // 200° about x is 160° the other way: the torque turns the body back through −160°, i.e. +x.
  in.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(200.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  const QuaternionPdOutput c = law.Evaluate(in);
  EXPECT_NEAR(c.error_angle_rad, 160.0 * kDegToRad, 1e-14);
  EXPECT_GT(c.T_c_B_Nm.x(), 0.0);
}

// One ideal-actuator closed loop of the law for a fixed reference; returns the state after `steps`.
struct LoopResult {
  double max_lyapunov_rise{0.0};   // max over steps of V(k+1) − V(k)
  double v0{0.0};
  double final_angle_rad{0.0};
  double final_rate_rad_s{0.0};
  bool crossed_switching_surface{false};  // the raw q_e,4 changed sign: the law switched branch
};

template <class ReferenceAt>
LoopResult Fly(const QuaternionPdLaw& law, const RigidBodyPlant& plant, RigidBodyState s, ReferenceAt reference_at,
               double dt_s, int steps) {
  const auto control = [&](double t, const RigidBodyState& st) {
    QuaternionPdInput in{st.q_IB, st.w_BI_B_rad_s, st.wheel_momentum_Nms, reference_at(t)};
    return Actuation{law.Evaluate(in).T_c_B_Nm, 0.0};
  };
  const auto evaluate = [&](double t, const RigidBodyState& st) {
    return law.Evaluate(QuaternionPdInput{st.q_IB, st.w_BI_B_rad_s, st.wheel_momentum_Nms, reference_at(t)});
  };
  LoopResult r;
  const auto raw_sign = [&](double t, const RigidBodyState& st) {
    return (reference_at(t).q_IR.conjugate() * st.q_IB).w() < 0.0;
  };
  const bool sign0 = raw_sign(0.0, s);
  double v = law.Lyapunov(evaluate(0.0, s));
  r.v0 = v;
  for (int k = 0; k < steps; ++k) {
    s = ContinuousStep(plant, s, k * dt_s, dt_s, control);
    const double v_next = law.Lyapunov(evaluate((k + 1) * dt_s, s));
    r.max_lyapunov_rise = std::max(r.max_lyapunov_rise, v_next - v);
    r.crossed_switching_surface = r.crossed_switching_surface || raw_sign((k + 1) * dt_s, s) != sign0;
    v = v_next;
  }
  const QuaternionPdOutput last = evaluate(steps * dt_s, s);
  r.final_angle_rad = last.error_angle_rad;
  r.final_rate_rad_s = last.w_BR_B_rad_s.norm();
  return r;
}

TEST(control_laws_quaternion_pd, SmallAngleResponseIsTheLinearisedSecondOrderSystem) {
  // K = k J, C = c J: θ̈ + c θ̇ + (k/2) θ = 0 on every axis, here a full inertia and a skew axis.
  QuaternionPdConfig config;
  config.k_1_s2 = 0.02;  // ω_n = 0.1 rad/s
  config.c_1_s = 0.06;   // ζ = c/√(2k) = 0.3
  const Eigen::Matrix3d J = FullInertia_kgm2();
  const QuaternionPdLaw law(config, J);
  const RigidBodyPlant plant(J);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.8, 0.52).normalized();
  constexpr double kTheta0 = 1e-3;
  RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(kTheta0, axis));
  const ReferenceAttitude inertial{};
  constexpr double kDt = 0.01;
  const int steps = 12000;  // 120 s: about two damped periods
  std::vector<double> t, theta;
  double max_model_error = 0.0;
  const double wn = std::sqrt(config.k_1_s2 / 2.0), zeta = config.c_1_s / std::sqrt(2.0 * config.k_1_s2);
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const auto control = [&](double, const RigidBodyState& st) {
    return Actuation{law.Evaluate(QuaternionPdInput{st.q_IB, st.w_BI_B_rad_s, 0.0, inertial}).T_c_B_Nm, 0.0};
  };
  for (int k = 0; k <= steps; ++k) {
    const double tk = k * kDt;
    const double th = 2.0 * s.q_IB.vec().dot(axis);
    t.push_back(tk);
    theta.push_back(th);
    const double model = kTheta0 * std::exp(-zeta * wn * tk) * (std::cos(wd * tk) + zeta * wn / wd * std::sin(wd * tk));
    max_model_error = std::max(max_model_error, std::fabs(th - model));
    s = ContinuousStep(plant, s, tk, kDt, control);
  }
  // The whole response within 1e-5 θ0 of the closed form (measured 1.3e-6: the nonlinear terms are
  // O(θ0) relative).
  EXPECT_LT(max_model_error, 1e-5 * kTheta0);
  // Measured natural frequency and damping: ω_d from zero crossings, ζ from the logarithmic
  // decrement of successive extrema.
  const double wd_measured = laws_test::ZeroCrossingFrequency_rad_s(t, theta);
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < theta.size(); ++i) {
    if (std::fabs(theta[i]) > std::fabs(theta[i - 1]) && std::fabs(theta[i]) >= std::fabs(theta[i + 1])) {
      peaks.push_back(std::fabs(theta[i]));
    }
  }
  ASSERT_GE(peaks.size(), 3u);
  const double delta = std::log(peaks[1] / peaks[2]);  // half-period decrement: ζπ/√(1−ζ²)
  const double zeta_measured = delta / std::sqrt(kPi * kPi + delta * delta);
  const double wn_measured = wd_measured / std::sqrt(1.0 - zeta_measured * zeta_measured);
  EXPECT_NEAR(wn_measured / wn, 1.0, 1e-5);  // measured: equal to 6 digits
  EXPECT_NEAR(zeta_measured / zeta, 1.0, 1e-5);
  RecordProperty("wn_measured_over_closed_form", Format(wn_measured / wn));
  RecordProperty("zeta_measured_over_closed_form", Format(zeta_measured / zeta));
  RecordProperty("max_deviation_over_theta0", Format(max_model_error / kTheta0));
}

struct RandomCase {
  const char* name;
  const char* label;
  bool per_axis;
  bool compensation;
  bool rotating_reference;
};

void PrintTo(const RandomCase& c, std::ostream* os) { *os << c.name; }

class control_laws_quaternion_pd_global : public ::testing::TestWithParam<RandomCase> {};

TEST_P(control_laws_quaternion_pd_global, ConvergesFromRandomStatesWithLyapunovNeverRising) {
  const RandomCase c = GetParam();
  const Eigen::Matrix3d J = FullInertia_kgm2();
  QuaternionPdConfig config;
  config.gyroscopic_compensation = c.compensation;
  if (c.per_axis) {
    // Case (1): K = k·1 (equal per-axis K) with unequal per-axis C, no compensation, inertial reference.
    config.form = QuaternionGainForm::kPerAxis;
    config.K_Nm = Eigen::Vector3d(2.0, 2.0, 2.0);
    config.C_Nms_rad = Eigen::Vector3d(10.0, 14.0, 8.0);
  } else {
    // Case (2): K = k J, C = c J with compensation, following the rotating orbital frame.
    config.k_1_s2 = 0.06;  // ω_n ≈ 0.17 rad/s
    config.c_1_s = 0.3;    // ζ ≈ 0.87
  }
  const QuaternionPdLaw law(config, J);
  // Inertia-scaled without compensation has no proof (K⁻¹(ω × H) ≠ 0): convergence only.
  const bool proven = law.HasLyapunovGuarantee();
  EXPECT_EQ(proven, c.per_axis || c.compensation);
  const RigidBodyPlant plant(J);
  CircularOrbitParameters p;
  p.inclination_rad = 1.0;
  const CircularOrbit orbit(p);
  const OrbitalTarget nadir(OrbitalTargetConfig{});

  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> rate(-0.3, 0.3);
  constexpr int kCases = 1000;
  constexpr double kDt = 0.1;
  constexpr int kSteps = 1500;  // 150 s
  double worst_rise = 0.0, worst_angle = 0.0, worst_rate = 0.0;
  int crossed = 0;
  for (int i = 0; i < kCases; ++i) {
    const Eigen::Quaterniond q_IR_fixed = RandomAttitude(rng);
    RigidBodyState s;
    s.q_IB = RandomAttitude(rng);
    s.w_BI_B_rad_s = Eigen::Vector3d(rate(rng), rate(rng), rate(rng));
    s.wheel_momentum_Nms = c.per_axis ? 0.0 : 0.5;  // a spinning wheel in the inertia-scaled cases
    const auto reference_at = [&](double t) {
      if (!c.rotating_reference) return ReferenceAttitude{q_IR_fixed, Eigen::Vector3d::Zero(), false};
      const CircularOrbit::State o = orbit.At(t);
      return nadir.At(OrbitalFrame{R_OI(o.r_I_m, o.v_I_m_s), w_OI_O(orbit.mean_motion_rad_s())});
    };
    const LoopResult r = Fly(law, plant, s, reference_at, kDt, kSteps);
    worst_rise = std::max(worst_rise, r.max_lyapunov_rise / r.v0);
    worst_angle = std::max(worst_angle, r.final_angle_rad);
    worst_rate = std::max(worst_rate, r.final_rate_rad_s);
    crossed += r.crossed_switching_surface ? 1 : 0;
  }
  // V never rises by more than integration error: measured ≤ 6e-15 V0 per step (round-off of V),
  // also in the steps where the law switches branch at q_e,4 = 0; the bound is 1e-12 V0.
  if (proven) {
    EXPECT_LT(worst_rise, 1e-12) << c.name;
  }
  // Large angles are really exercised: some runs spin through the switching surface (39 and 47
  // of the 1000 with this seed).
  EXPECT_GE(crossed, 20) << c.name;
  EXPECT_LT(worst_angle, 1e-4) << c.name;
  EXPECT_LT(worst_rate, 1e-5) << c.name;
  RecordProperty("worst_relative_lyapunov_rise", Format(worst_rise));
  RecordProperty("worst_final_angle_rad", Format(worst_angle));
  RecordProperty("worst_final_rate_rad_s", Format(worst_rate));
  RecordProperty("runs_through_switching_surface", crossed);
}

INSTANTIATE_TEST_SUITE_P(Cases, control_laws_quaternion_pd_global,
                         ::testing::Values(
                             RandomCase{"equal per-axis K, no compensation, inertial", "PerAxisEqualK", true, false,
                                        false},
                             RandomCase{"K = kJ, compensation, nadir in orbit", "InertiaScaledNadir", false, true,
                                        true},
                             RandomCase{"K = kJ, no compensation, inertial (no proof)", "InertiaScaledUncompensated",
                                        false, false, false}),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(control_laws_quaternion_pd, CompensatedInertiaScaledLawRotatesAboutTheEigenAxis) {
  QuaternionPdConfig config;
  config.k_1_s2 = 0.02;
  config.c_1_s = 0.2;
  config.gyroscopic_compensation = true;
  const Eigen::Matrix3d J = FullInertia_kgm2();
  const QuaternionPdLaw law(config, J);
  const RigidBodyPlant plant(J);
  const Eigen::Vector3d axis = Eigen::Vector3d(-0.2, 0.9, 0.4).normalized();
  RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(150.0 * kDegToRad, axis));  // rest-to-rest, 150°
  s.wheel_momentum_Nms = 0.3;  // the compensation also cancels the wheel's gyroscopic torque
  const ReferenceAttitude inertial{};
  const auto control = [&](double, const RigidBodyState& st) {
    return Actuation{
        law.Evaluate(QuaternionPdInput{st.q_IB, st.w_BI_B_rad_s, st.wheel_momentum_Nms, inertial}).T_c_B_Nm, 0.0};
  };
  double worst_off_axis = 0.0;
  for (int k = 0; k < 6000; ++k) {
    s = ContinuousStep(plant, s, k * 0.05, 0.05, control);
    const Eigen::Vector3d v = s.q_IB.vec();
    if (v.norm() > 1e-6) worst_off_axis = std::max(worst_off_axis, v.normalized().cross(axis).norm());
  }
  EXPECT_LT(worst_off_axis, 1e-9);
  EXPECT_LT(2.0 * std::asin(std::min(1.0, s.q_IB.vec().norm())), 1e-6);
}

TEST(control_laws_quaternion_pd, ReachesFullRangeEulerOffsetsFromTheOrbitalFrame) {
  const Eigen::Matrix3d J = Eigen::Vector3d(30, 40, 20).asDiagonal();
  QuaternionPdConfig config;
  config.k_1_s2 = 0.02;
  config.c_1_s = 0.2;
  config.gyroscopic_compensation = true;
  const QuaternionPdLaw law(config, J);
  const RigidBodyPlant plant(J);
  CircularOrbitParameters p;
  p.inclination_rad = 0.9;
  const CircularOrbit orbit(p);
  const double offsets[][3] = {{-170.0, 60.0, 178.0}, {179.0, -89.0, -120.0}, {10.0, 5.0, -179.5}};
  for (const auto& o : offsets) {
    OrbitalTargetConfig tc;
    tc.roll_rad = o[0] * kDegToRad;
    tc.pitch_rad = o[1] * kDegToRad;
    tc.yaw_rad = o[2] * kDegToRad;
    const OrbitalTarget target(tc);
    const auto frame_at = [&](double t) {
      const CircularOrbit::State st = orbit.At(t);
      return OrbitalFrame{R_OI(st.r_I_m, st.v_I_m_s), w_OI_O(orbit.mean_motion_rad_s())};
    };
    RigidBodyState s;
    s.q_IB = Eigen::Quaterniond(Eigen::Matrix3d(frame_at(0.0).R_OI.transpose()));  // start at B = O
    const auto control = [&](double t, const RigidBodyState& st) {
      return Actuation{law.Evaluate(QuaternionPdInput{st.q_IB, st.w_BI_B_rad_s, 0.0, target.At(frame_at(t))}).T_c_B_Nm,
                       0.0};
    };
    constexpr double kDt = 0.1;
    const int steps = 3000;
    for (int k = 0; k < steps; ++k) s = ContinuousStep(plant, s, k * kDt, kDt, control);
    // R_BO of the body against R_RO = R1 R2 R3 of the commanded angles (the definition).
    const Eigen::Matrix3d R_BO = s.q_IB.conjugate().toRotationMatrix() * frame_at(steps * kDt).R_OI.transpose();
    const Eigen::Matrix3d R_RO = R_BO_Nonlinear(EulerAngles321{tc.roll_rad, tc.pitch_rad, tc.yaw_rad});
    EXPECT_LT((R_BO - R_RO).norm(), 1e-6) << o[0] << " " << o[1] << " " << o[2];
  }
}

TEST(control_laws_quaternion_pd, LyapunovGuaranteeIsReportedOnlyWhereItIsProven) {
  const Eigen::Matrix3d J = FullInertia_kgm2();
  QuaternionPdConfig c;  // inertia-scaled, no compensation, unequal inertia: not proven
  EXPECT_FALSE(QuaternionPdLaw(c, J).HasLyapunovGuarantee());
  c.gyroscopic_compensation = true;
  EXPECT_TRUE(QuaternionPdLaw(c, J).HasLyapunovGuarantee());
  c.form = QuaternionGainForm::kPerAxis;
  c.K_Nm = Eigen::Vector3d(1.0, 2.0, 3.0);  // K⁻¹J not symmetric for a full J
  EXPECT_FALSE(QuaternionPdLaw(c, J).HasLyapunovGuarantee());
  EXPECT_TRUE(QuaternionPdLaw(c, Eigen::Vector3d(30, 40, 20).asDiagonal()).HasLyapunovGuarantee());
  c.gyroscopic_compensation = false;
  c.K_Nm = Eigen::Vector3d(2.0, 2.0, 2.0);
  EXPECT_TRUE(QuaternionPdLaw(c, J).HasLyapunovGuarantee());
}

TEST(control_laws_quaternion_pd, BadGainsAndInertiaAreRejectedWithTheFieldNamed) {
  const auto message = [](const QuaternionPdConfig& c, const Eigen::Matrix3d& J) -> std::string {
    try {
      QuaternionPdLaw law(c, J);
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  const Eigen::Matrix3d J = Eigen::Vector3d(1, 2, 3).asDiagonal();
  QuaternionPdConfig c;
  c.k_1_s2 = 0.0;
  EXPECT_EQ(message(c, J).rfind("k_1_s2: ", 0), 0u);
  c = QuaternionPdConfig{};
  c.c_1_s = std::nan("");
  EXPECT_EQ(message(c, J).rfind("c_1_s: ", 0), 0u);
  c = QuaternionPdConfig{};
  c.form = QuaternionGainForm::kPerAxis;
  c.C_Nms_rad.y() = -1.0;
  EXPECT_EQ(message(c, J).rfind("C_Nms_rad: ", 0), 0u);
  Eigen::Matrix3d bad = J;
  bad(0, 1) = 0.1;
  EXPECT_EQ(message(QuaternionPdConfig{}, bad).rfind("inertia_kgm2: must be symmetric", 0), 0u);
  EXPECT_EQ(message(QuaternionPdConfig{}, -J).rfind("inertia_kgm2: must be positive definite", 0), 0u);
}

}  // namespace
}  // namespace magsim
