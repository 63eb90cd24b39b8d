// Momentum-bias laws and closed forms of control/laws/momentum_bias.hpp.
// Truth sources: the full nonlinear rigid-body plant with a wheel (dynamics/rigid_body.hpp) on a
// circular orbit (orbits/), with and without gravity gradient (dynamics/gravity_gradient.hpp), whose
// simulated frequencies and decay rates are measured (zero crossings, envelope fits) and compared with
// the closed-form quartic, the linear closed-loop eigenvalues and the design approximations; the
// closed-form spin-up ramp/exponential and the conservation of total angular momentum; the paper's
// Eq. 24 allocation (control/allocation.hpp) as the independent rod/wheel split for the magnetic
// capture.
#include "control/laws/momentum_bias.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "control/allocation/allocation.hpp"
#include "control/laws/acquisition_exit.hpp"
#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "dynamics/disturbances/gravity_gradient.hpp"
#include "dynamics/rigid_body.hpp"
#include "laws_test_support.hpp"
#include "validate_message.hpp"
#include "orbits/orbit.hpp"

namespace magsim {
namespace {

using laws_test::Actuation;
using laws_test::ContinuousStep;

const Eigen::Vector3d kInertia_kgm2(30.0, 40.0, 20.0);  // the paper's principal moments

std::string Format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.7g", v);
  return buffer;
}

CircularOrbit Orbit(double inclination_deg) {
  CircularOrbitParameters p;
  p.altitude_m = 500e3;
  p.inclination_rad = inclination_deg * kDegToRad;
  return CircularOrbit(p);
}

// The orbital frame and the body's attitude and rate relative to it.
struct Relative {
  Eigen::Matrix3d R_OI;
  Eigen::Quaterniond q_OB;
  Eigen::Vector3d w_BO_B;
  Eigen::Vector3d r_B_m;
};

Relative RelativeToO(const CircularOrbit& orbit, double t, const RigidBodyState& s) {
  const CircularOrbit::State o = orbit.At(t);
  Relative rel;
  rel.R_OI = R_OI(o.r_I_m, o.v_I_m_s);
  const Eigen::Quaterniond q_OI(rel.R_OI);
  rel.q_OB = (q_OI * s.q_IB).normalized();
  rel.w_BO_B = s.w_BI_B_rad_s - rel.q_OB.conjugate() * w_OI_O(orbit.mean_motion_rad_s());
  rel.r_B_m = s.q_IB.conjugate() * o.r_I_m;
  return rel;
}

// Body at the 3-2-1 angles e relative to O with the given rate relative to O, wheel at h_w.
RigidBodyState StartInOrbit(const CircularOrbit& orbit, const EulerAngles321& e, const Eigen::Vector3d& w_BO_B,
                            double h_w) {
  const CircularOrbit::State o = orbit.At(0.0);
  const Eigen::Matrix3d R_BO = R_BO_Nonlinear(e);
  RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(Eigen::Matrix3d((R_BO * R_OI(o.r_I_m, o.v_I_m_s)).transpose())).normalized();
  s.w_BI_B_rad_s = w_BO_B + R_BO * w_OI_O(orbit.mean_motion_rad_s());
  s.wheel_momentum_Nms = h_w;
  return s;
}

EulerAngles321 Angles(const Relative& rel) { return Euler321From_R_BO(rel.q_OB.conjugate().toRotationMatrix()); }

TEST(control_laws_momentum_bias, FreeBodyWithBiasNutatesAtTheClosedFormFrequency) {
  const RigidBodyPlant plant(kInertia_kgm2.asDiagonal());
  RigidBodyState s;
  s.wheel_momentum_Nms = -1.0;
  s.w_BI_B_rad_s = Eigen::Vector3d(1e-4, 0.0, 0.0);  // a roll nudge
  const double expected = NutationFrequency_rad_s(-1.0, kInertia_kgm2.x(), kInertia_kgm2.z());
  constexpr double kDt = 0.1;
  std::vector<double> t, wx;
  for (int k = 0; k < 16000; ++k) {  // ten nutation periods
    t.push_back(k * kDt);
    wx.push_back(s.w_BI_B_rad_s.x());
    s = plant.Step(s, Eigen::Vector3d::Zero(), 0.0, kDt);
  }
  const double measured = laws_test::ZeroCrossingFrequency_rad_s(t, wx);
  RecordProperty("measured_over_closed_form", Format(measured / expected));
  EXPECT_NEAR(measured / expected, 1.0, 1e-5);  // measured: equal to 7 digits
  // n = 0: the quartic's fast root is the same closed form.
  const RollYawModes modes = RollYawFrequencies(kInertia_kgm2, 0.0, -1.0, false);
  EXPECT_NEAR(modes.nutation_rad_s, expected, 1e-15);
}

// The nutation (largest |Im|) and orbital-rate (smallest |Im|) eigenvalues and real eigenvectors.
struct Mode {
  std::complex<double> lambda;
  Eigen::Vector4d start;  // Re of the eigenvector, state (φ, ψ, φ̇, ψ̇)
};
std::pair<Mode, Mode> FastAndSlowModes(const Eigen::Matrix4d& A) {
  const Eigen::EigenSolver<Eigen::Matrix4d> eig(A);
  int fast = 0, slow = 0;
  for (int i = 1; i < 4; ++i) {
    if (std::fabs(eig.eigenvalues()[i].imag()) > std::fabs(eig.eigenvalues()[fast].imag())) fast = i;
    if (std::fabs(eig.eigenvalues()[i].imag()) < std::fabs(eig.eigenvalues()[slow].imag())) slow = i;
  }
  return {Mode{eig.eigenvalues()[fast], eig.eigenvectors().col(fast).real()},
          Mode{eig.eigenvalues()[slow], eig.eigenvectors().col(slow).real()}};
}

// Body started on one linear mode (state (φ, ψ, φ̇, ψ̇) scaled to `angle` of roll/yaw amplitude).
RigidBodyState StartOnMode(const CircularOrbit& orbit, const Mode& m, double angle, double h_w) {
  const Eigen::Vector4d x = m.start * (angle / std::hypot(m.start[0], m.start[1]));
  return StartInOrbit(orbit, EulerAngles321{x[0], 0.0, x[1]}, Eigen::Vector3d(x[2], 0.0, x[3]), h_w);
}

class control_laws_momentum_bias_orbit : public ::testing::TestWithParam<bool> {};

TEST_P(control_laws_momentum_bias_orbit, BothRollYawModesMatchTheQuartic) {
  const bool gg = GetParam();
  const CircularOrbit orbit = Orbit(0.0);
  const RigidBodyPlant plant(kInertia_kgm2.asDiagonal());
  const Eigen::Matrix3d J = kInertia_kgm2.asDiagonal();
  constexpr double kHw = -0.3;
  const double n = orbit.mean_motion_rad_s();
  const RollYawModes modes = RollYawFrequencies(kInertia_kgm2, n, kHw, gg);
  ASSERT_TRUE(modes.oscillatory);
  // Start each mode alone (the open-loop linear model's eigenvector: zero gains) and measure its
  // frequency from the zero crossings of the roll angle on the nonlinear plant.
  MomentumBiasPointingConfig open_loop;
  open_loop.precession_rate_1_s = 0.0;
  open_loop.nutation_damping_Nms_rad = 0.0;
  const auto [fast, slow] = FastAndSlowModes(RollYawClosedLoopMatrix(kInertia_kgm2, n, kHw, gg, open_loop));
  const auto measure = [&](const Mode& m, double dt, double duration_s) {
    RigidBodyState s = StartOnMode(orbit, m, 1e-3, kHw);
    std::vector<double> t, roll;
    for (int k = 0; k * dt <= duration_s; ++k) {
      const Relative rel = RelativeToO(orbit, k * dt, s);
      t.push_back(k * dt);
      roll.push_back(Angles(rel).roll_rad);
      const Eigen::Vector3d T = gg ? GravityGradientTorque_B_Nm(J, rel.r_B_m) : Eigen::Vector3d::Zero();
      s = plant.Step(s, T, 0.0, dt);
    }
    return laws_test::ZeroCrossingFrequency_rad_s(t, roll);
  };
  const double nutation = measure(fast, 0.1, 10.0 * 2.0 * kPi / modes.nutation_rad_s);
  const double orbital = measure(slow, 0.5, 6.0 * 2.0 * kPi / modes.orbital_rad_s);
  RecordProperty("nutation_measured_over_quartic", Format(nutation / modes.nutation_rad_s));
  RecordProperty("orbital_measured_over_quartic", Format(orbital / modes.orbital_rad_s));
  RecordProperty("orbital_quartic_over_n", Format(modes.orbital_rad_s / n));
  RecordProperty("nutation_quartic_over_approximation",
                 Format(modes.nutation_rad_s / NutationFrequency_rad_s(kHw, kInertia_kgm2.x(), kInertia_kgm2.z())));
  // The linear model's eigenvalues are the quartic's roots (two derivations of the same model).
  EXPECT_NEAR(std::fabs(fast.lambda.imag()), modes.nutation_rad_s, 1e-12);
  EXPECT_NEAR(std::fabs(slow.lambda.imag()), modes.orbital_rad_s, 1e-12);
  // Measured within 1e-6 (torque-free and with gravity gradient); the quartic's nutation root is
  // 5.5 % (6.2 %) above |h|/√(I_x I_z) at this small bias, its orbital root 9.1 % above n with
  // gravity gradient: the closed form is the exact quartic, not the approximations.
  EXPECT_NEAR(nutation / modes.nutation_rad_s, 1.0, 1e-5);
  EXPECT_NEAR(orbital / modes.orbital_rad_s, 1.0, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(GravityGradient, control_laws_momentum_bias_orbit, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "WithGravityGradient" : "TorqueFree"; });

MomentumBiasPointingConfig PaperLikeGains() {
  MomentumBiasPointingConfig c;
  c.bias_momentum_Nms = -1.0;
  c.precession_rate_1_s = 1e-3;
  c.nutation_damping_Nms_rad = 0.12;  // nutation decay ≈ 0.12·50/1200 − σ = 0.004 /s
  c.pitch_stiffness_Nm_rad = 2e-3;
  c.pitch_damping_Nms_rad = 0.1;
  return c;
}

TEST(control_laws_momentum_bias, IdealTorqueClosedLoopDecaysAtTheLinearAndDesignRates) {
  const CircularOrbit orbit = Orbit(0.0);
  const RigidBodyPlant plant(kInertia_kgm2.asDiagonal());
  const MomentumBiasPointingConfig c = PaperLikeGains();
  c.Validate();
  const auto [fast, slow] =
      FastAndSlowModes(RollYawClosedLoopMatrix(kInertia_kgm2, orbit.mean_motion_rad_s(), -1.0, false, c));
  const MomentumBiasRates design = MomentumBiasDesignRates(c, kInertia_kgm2);
  // The law with ideal actuators: roll/yaw torque applied as external torque, pitch by the wheel.
  const auto control = [&](double t, const RigidBodyState& st) {
    const Relative rel = RelativeToO(orbit, t, st);
    const MomentumBiasOutput out = MomentumBiasPointing(c, MomentumBiasInput{rel.q_OB, rel.w_BO_B});
    return Actuation{Eigen::Vector3d(out.T_c_B_Nm.x(), 0.0, out.T_c_B_Nm.z()), out.T_c_B_Nm.y()};
  };
  // Each mode is started alone (its eigenvector, scaled to `angle`) on the nonlinear plant and its
  // decay measured: nutation from the peaks of |ω_BO,x|, precession from the roll/yaw amplitude.
  const auto fly = [&](const Mode& m, double angle, double duration_s, bool nutation) {
    RigidBodyState s = StartOnMode(orbit, m, angle, -1.0);
    constexpr double kDt = 0.5;
    std::vector<double> times, values;
    double prev2 = 0, prev1 = 0;
    for (int k = 0; k * kDt <= duration_s; ++k) {
      const double t = k * kDt;
      const Relative rel = RelativeToO(orbit, t, s);
      if (nutation) {
        const double wx = std::fabs(rel.w_BO_B.x());
        if (k >= 2 && prev1 > prev2 && prev1 >= wx) {
          times.push_back(t - kDt);
          values.push_back(prev1);
        }
        prev2 = prev1;
        prev1 = wx;
      } else if (k % 20 == 0) {
        const EulerAngles321 e = Angles(rel);
        times.push_back(t);
        values.push_back(std::hypot(e.roll_rad, e.yaw_rad));
      }
      s = ContinuousStep(plant, s, t, kDt, control);
    }
    return laws_test::LogDecayRate_1_s(times, values);
  };
  const double nutation_measured = fly(fast, 0.5 * kDegToRad, 1000.0, true);
  const double precession_measured = fly(slow, 2.0 * kDegToRad, 8000.0, false);
  RecordProperty("nutation_decay_measured", Format(nutation_measured));
  RecordProperty("nutation_decay_linear_model", Format(-fast.lambda.real()));
  RecordProperty("nutation_decay_design", Format(design.nutation_decay_1_s));
  RecordProperty("precession_decay_measured", Format(precession_measured));
  RecordProperty("precession_decay_linear_model", Format(-slow.lambda.real()));
  RecordProperty("precession_decay_design", Format(design.precession_decay_1_s));
  // Measured: the nonlinear loop decays at the linear model's rates within 4e-5 (nutation) and
  // 2e-4 (precession); the design approximations are 2 % and 7 % off the exact linear rates.
  EXPECT_NEAR(nutation_measured / -fast.lambda.real(), 1.0, 1e-3);
  EXPECT_NEAR(precession_measured / -slow.lambda.real(), 1.0, 1e-3);
  EXPECT_NEAR(design.nutation_decay_1_s / -fast.lambda.real(), 1.0, 0.05);
  EXPECT_NEAR(design.precession_decay_1_s / -slow.lambda.real(), 1.0, 0.10);
}

TEST(control_laws_momentum_bias, WheelMomentumAlongPlusYIsUnstableOnceDamped) {
  const double n = Orbit(0.0).mean_motion_rad_s();
  MomentumBiasPointingConfig damping_only = PaperLikeGains();
  damping_only.precession_rate_1_s = 0.0;
  const auto max_re = [&](double h_w) {
    const Eigen::EigenSolver<Eigen::Matrix4d> eig(RollYawClosedLoopMatrix(kInertia_kgm2, n, h_w, false, damping_only));
    double m = -1e9;
    for (int i = 0; i < 4; ++i) m = std::max(m, eig.eigenvalues()[i].real());
    return m;
  };
  EXPECT_LT(max_re(-1.0), 0.0);
  EXPECT_GT(max_re(+1.0), 0.0);
  // Undamped, +y is still oscillatory (gyroscopic stabilisation), which damping destroys.
  EXPECT_TRUE(RollYawFrequencies(kInertia_kgm2, n, +1.0, false).oscillatory);
  MomentumBiasPointingConfig bad = PaperLikeGains();
  bad.bias_momentum_Nms = +1.0;
  EXPECT_THROW(bad.Validate(), InputError);
}

TEST(control_laws_momentum_bias, MagneticRollYawControlThroughTheBiasCapturesNadir) {
  // Rods on x and z (paper Eq. 24 splits the demand: m_x = T_z/B_y, m_z = −T_x/B_y, the wheel takes
  // the y remainder), aligned dipole, 500 km, i = 50°, gravity gradient on; sampled every second.
  const CircularOrbit orbit = Orbit(50.0);
  const Eigen::Matrix3d J = kInertia_kgm2.asDiagonal();
  const RigidBodyPlant plant(J);
  const MomentumBiasPointingConfig c = PaperLikeGains();
  RigidBodyState s = StartInOrbit(orbit, EulerAngles321{10.0 * kDegToRad, 5.0 * kDegToRad, 20.0 * kDegToRad},
                                  Eigen::Vector3d::Zero(), -1.0);
  const double period = 2.0 * kPi / orbit.mean_motion_rad_s();
  // Captured: z within 0.5° and |w_BO| < 1e-4 rad/s at every sample for 600 s (the sequencer's hold).
  constexpr int kCaptureHoldSamples = 600;
  int captured_since = -1;  // first sample of the current run of captured samples
  double capture_time = -1.0, worst_after = 0.0, max_rod = 0.0;
  const int steps = static_cast<int>(8.0 * period);
  for (int k = 0; k < steps; ++k) {
    const Relative rel = RelativeToO(orbit, k, s);
    const Eigen::Vector3d B_B = s.q_IB.conjugate() * laws_test::AlignedDipole_I_T(orbit.At(k).r_I_m);
    const MomentumBiasOutput out = MomentumBiasPointing(c, MomentumBiasInput{rel.q_OB, rel.w_BO_B});
    const AllocationResult a = AllocateEq24(out.T_c_B_Nm, B_B);
    max_rod = std::max(max_rod, a.m_B_Am2.cwiseAbs().maxCoeff());
    const double nadir_error = AxisPointingError_rad(rel.q_OB, Eigen::Vector3d::UnitZ());
    if (!CaptureCondition(0.5 * kDegToRad, 1e-4, rel.q_OB, rel.w_BO_B)) {
      captured_since = -1;
    } else if (captured_since < 0) {
      captured_since = k;
    }
    if (capture_time < 0.0 && captured_since >= 0 && k - captured_since >= kCaptureHoldSamples) capture_time = k;
    if (k > 6.0 * period) worst_after = std::max(worst_after, nadir_error);
    s = plant.Step(s, a.m_B_Am2.cross(B_B) + GravityGradientTorque_B_Nm(J, rel.r_B_m), a.tau_wheel_Nm, 1.0);
  }
  const EulerAngles321 final_angles = Angles(RelativeToO(orbit, steps, s));
  RecordProperty("capture_time_orbits", Format(capture_time / period));
  RecordProperty("worst_nadir_error_orbits_6_to_8_deg", Format(worst_after * kRadToDeg));
  RecordProperty("final_yaw_deg", Format(final_angles.yaw_rad * kRadToDeg));
  RecordProperty("max_rod_dipole_Am2", Format(max_rod));
  RecordProperty("final_wheel_momentum_Nms", Format(s.wheel_momentum_Nms));
  // Measured: captured (z within 0.5°, |w_BO| < 1e-4 rad/s, held 600 s) after 0.51 orbit; no
  // disturbance but gravity gradient, so the errors then decay to round-off; rods ≤ 17.5 A·m².
  EXPECT_GT(capture_time, 0.0);
  EXPECT_LT(capture_time, 2.0 * period);
  EXPECT_LT(worst_after, 0.1 * kDegToRad);
  EXPECT_LT(std::fabs(final_angles.yaw_rad), 0.1 * kDegToRad);
}

TEST(control_laws_momentum_bias, SpinUpFollowsTheRampThenTheExponentialAndKeepsTotalMomentum) {
  WheelSpinUpConfig c;
  c.bias_momentum_Nms = -0.5;
  c.gain_1_s = 0.01;
  c.max_torque_Nm = 2e-3;
  c.Validate();
  const RigidBodyPlant plant(kInertia_kgm2.asDiagonal());
  RigidBodyState s;  // at rest, wheel stopped
  const auto control = [&](double, const RigidBodyState& st) {
    return Actuation{Eigen::Vector3d::Zero(), SpinUpWheelTorque_Nm(c, st.wheel_momentum_Nms)};
  };
  // Closed form: ḣ_w = −τ_max while k |h_w − h_b| > τ_max (until h_w − h_b = τ_max/k = 0.2, at
  // t1 = 0.3/τ_max = 150 s), then h_w − h_b = 0.2 exp(−k (t − t1)).
  const auto h_exact = [&](double t) {
    const double t1 = (0.0 - c.bias_momentum_Nms - c.max_torque_Nm / c.gain_1_s) / c.max_torque_Nm;
    if (t <= t1) return -c.max_torque_Nm * t;
    return c.bias_momentum_Nms + c.max_torque_Nm / c.gain_1_s * std::exp(-c.gain_1_s * (t - t1));
  };
  constexpr double kDt = 0.5;  // 150 s is a step boundary: the clamp's kink falls between steps
  double worst = 0.0, worst_momentum = 0.0, worst_rate = 0.0;
  // Spun up: within 5 % of the bias at every sample for 60 s (the sequencer's hold).
  constexpr double kTolerance = 0.05, kHold_s = 60.0;
  const int hold_samples = static_cast<int>(kHold_s / kDt);
  int within_since = -1;
  double exit_time = -1.0;
  for (int k = 1; k <= 1600; ++k) {
    s = ContinuousStep(plant, s, (k - 1) * kDt, kDt, control);
    worst = std::max(worst, std::fabs(s.wheel_momentum_Nms - h_exact(k * kDt)));
    worst_momentum = std::max(worst_momentum, plant.AngularMomentum_I_Nms(s).norm());
    // The body takes the reaction: I_y ω_y = −h_w (it started at rest).
    worst_rate = std::max(worst_rate, std::fabs(s.w_BI_B_rad_s.y() + s.wheel_momentum_Nms / kInertia_kgm2.y()));
    if (!SpinUpCondition(kTolerance, s.wheel_momentum_Nms, c.bias_momentum_Nms)) {
      within_since = -1;
    } else if (within_since < 0) {
      within_since = k;
    }
    if (exit_time < 0.0 && within_since >= 0 && k - within_since >= hold_samples) exit_time = k * kDt;
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_momentum, 1e-13);
  EXPECT_LT(worst_rate, 1e-14);
  // Exit: within 5 % (0.025 N·m·s) from t = t1 + ln(0.2/0.025)/k = 150 + 207.94 s, held 60 s.
  const double enter = 150.0 + std::log(0.2 / 0.025) / c.gain_1_s;
  EXPECT_NEAR(exit_time, std::ceil(enter / kDt) * kDt + kHold_s, 1e-9);
}

TEST(control_laws_momentum_bias, SpinUpTorqueIsClampedToTheRateLimit) {
  WheelSpinUpConfig c;
  c.bias_momentum_Nms = -0.5;
  c.gain_1_s = 0.01;
  c.max_torque_Nm = 2e-3;
  EXPECT_EQ(SpinUpWheelTorque_Nm(c, 0.0), 2e-3);    // far: the limit, sign so that ḣ_w < 0
  EXPECT_EQ(SpinUpWheelTorque_Nm(c, -1.0), -2e-3);  // overshoot: back with the limit
  EXPECT_NEAR(SpinUpWheelTorque_Nm(c, -0.45), 0.01 * 0.05, 1e-18);  // near: linear
}

TEST(control_laws_momentum_bias, ConfigsAreValidatedWithTheFieldNamed) {
  using laws_test::NamesField;
  const auto message = [](const auto& c) { return laws_test::ValidateMessage(c); };
  EXPECT_EQ(message(MomentumBiasPointingConfig{}), "accepted");
  EXPECT_EQ(message(WheelSpinUpConfig{}), "accepted");
  MomentumBiasPointingConfig p;
  p.bias_momentum_Nms = 0.0;
  EXPECT_TRUE(NamesField(message(p), "bias_momentum_Nms"));
  p = MomentumBiasPointingConfig{};
  p.precession_rate_1_s = 0.2;
  EXPECT_EQ(message(p), "precession_rate_1_s: must be in [0, 0.1]");
  p = MomentumBiasPointingConfig{};
  p.pitch_stiffness_Nm_rad = 0.0;
  EXPECT_TRUE(NamesField(message(p), "pitch_stiffness_Nm_rad"));
  WheelSpinUpConfig w;
  w.max_torque_Nm = std::nan("");
  EXPECT_TRUE(NamesField(message(w), "max_torque_Nm"));
}

}  // namespace
}  // namespace magsim
