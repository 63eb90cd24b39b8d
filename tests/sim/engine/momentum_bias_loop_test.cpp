// The momentum-bias acquisition in the closed loop (configs/momentum_bias_acquisition.yaml: I =
// diag(2.0, 1.8, 1.6) kg·m², h_b = −0.1 N·m·s, 500 km circular, IGRF-12 truth). Truth sources:
//  - the bias's gyroscopic stiffness against its closed form: with the magnetic gains at zero and no
//    gravity gradient, a small roll-rate kick makes roll/yaw oscillate at the nutation root of the
//    undamped quartic (RollYawFrequencies, exact for the linear model) and at |h|/√(I_x I_z)
//    (NutationFrequency_rad_s, its h ≫ n I approximation); measured from zero crossings in the log;
//  - with the gains on, the decay of each roll/yaw mode against the eigenvalues of the linear closed
//    loop (RollYawClosedLoopMatrix) and the design rates (MomentumBiasDesignRates): the logged state
//    (φ, ψ, ω_x, ω_z) is projected onto the matrix's eigenvectors and each modal amplitude's log is
//    fitted by a line (an independent measurement: nothing of the law's code is reused);
//  - the shipped sequence: each exit sample replayed from the logged rates and wheel momenta by the
//    hold rule of control/modes/mode_sequencer.hpp (a plain loop here), and the final nadir error.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "control/laws/momentum_bias.hpp"
#include "core/constants.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/engine/closed_loop.hpp"
#include "tests/support/loop_samples.hpp"

namespace magsim {
namespace {

using magsim_test::LoopSample;

const std::string kAcquisition = std::string(MAGSIM_SOURCE_DIR) + "/configs/momentum_bias_acquisition.yaml";
const Eigen::Vector3d kInertia(2.0, 1.8, 1.6);  // the config's principal moments [kg·m²]
constexpr double kBias_Nms = -0.1;

double MeanMotion_rad_s() {  // 500 km circular: n = √(μ/a³)
  const double a = kOrbitReferenceRadius_m + 500e3;
  return std::sqrt(kEarthMu_m3_s2 / (a * a * a));
}

// Pointing from the wheel at the bias (no detumbling, no spin-up): momentum_bias alone, one loop whose
// model is the truth (so the rods make exactly the demand), no gravity gradient, 0.25 s steps.
std::vector<std::string> PointingOnly(double duration_s) {
  return {"modes=null", "bdot=null", "spin_up=null", "unloading=null", "controller.law=momentum_bias",
          "spacecraft.initial_wheel_momentum_Nms=-0.1", "disturbances.gravity_gradient=false",
          "actuators.rods.max_dipole_Am2=.inf",
          "loops=[{name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}]",
          "duration_s=" + std::to_string(static_cast<int>(duration_s)), "step_s=0.25", "controller.control_period_s=0.25",
          "output.log_interval_s=0.25"};
}

std::vector<LoopSample> RunLogged(const std::vector<std::string>& sets) {
  const ScenarioConfig c = LoadScenarioConfig(kAcquisition, sets);
  std::vector<LoopSample> log;
  RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t, const LoopSample& s) { log.push_back(s); }));
  return log;
}

// Angular frequency from the upward zero crossings of y(t) (linear interpolation between rows).
double CrossingFrequency_rad_s(const std::vector<LoopSample>& log, int axis) {
  std::vector<double> up;
  for (std::size_t i = 0; i + 1 < log.size(); ++i) {
    const double a = log[i].w_BI_B_rad_s[axis], b = log[i + 1].w_BI_B_rad_s[axis];
    if (a <= 0.0 && b > 0.0) up.push_back(log[i].time_s - a * (log[i + 1].time_s - log[i].time_s) / (b - a));
  }
  EXPECT_GE(up.size(), 10u);
  return 2.0 * kPi * static_cast<double>(up.size() - 1) / (up.back() - up.front());
}

TEST(MomentumBiasLoop, UndampedRollYawOscillateAtTheNutationFrequency) {
  std::vector<std::string> sets = PointingOnly(3000.0);
  sets.insert(sets.end(), {"momentum_bias.precession_rate_1_s=0", "momentum_bias.nutation_damping_Nms_rad=0",
                           "spacecraft.initial_attitude_deg=[0, 0, 0]", "spacecraft.initial_rate_deg_s=[0.02, 0, 0]"});
  const std::vector<LoopSample> log = RunLogged(sets);
  // Zero roll/yaw gains: the rods are never asked for anything (Eq. 24 of a zero x/z demand).
  for (const LoopSample& s : log) ASSERT_EQ(s.m_B_Am2.norm(), 0.0) << s.time_s;
  const RollYawModes modes = RollYawFrequencies(kInertia, MeanMotion_rad_s(), kBias_Nms, false);
  ASSERT_TRUE(modes.oscillatory);
  const double approx = NutationFrequency_rad_s(kBias_Nms, kInertia.x(), kInertia.z());  // 0.0559017 rad/s
  for (int axis : {0, 2}) {
    const double measured = CrossingFrequency_rad_s(log, axis);
    // Measured 0.0559029 (x and z) against the quartic's 0.0559016 and |h|/√(I_x I_z) = 0.0559017:
    // 2.4e-5 relative, the orbital-rate mode (0.0011 rad/s) shifting the crossings; the tolerance
    // leaves four times that.
    EXPECT_NEAR(measured / modes.nutation_rad_s, 1.0, 1e-4) << "axis " << axis;
    EXPECT_NEAR(measured / approx, 1.0, 1e-3) << "axis " << axis;
  }
}

// Least-squares slope of log|z_k(t)| over [t0, t1], z = V⁻¹ (φ, ψ, ω_x, ω_z) with V the eigenvectors.
double ModalDecay_1_s(const std::vector<LoopSample>& log, const Eigen::Matrix4cd& V_inv, int mode, double t0, double t1) {
  double st = 0, sy = 0, stt = 0, sty = 0, count = 0;
  for (const LoopSample& s : log) {
    if (s.time_s < t0 || s.time_s > t1) continue;
    const Eigen::Vector4d x(s.attitude_rad[0], s.attitude_rad[2], s.w_BO_B_rad_s.x(), s.w_BO_B_rad_s.z());
    const double y = std::log(std::abs((V_inv * x.cast<std::complex<double>>())(mode)));
    st += s.time_s, sy += y, stt += s.time_s * s.time_s, sty += s.time_s * y, count += 1.0;
  }
  return -(count * sty - st * sy) / (count * stt - st * st);
}

double MeanWheelMomentum_Nms(const std::vector<LoopSample>& log, double t0, double t1) {
  double sum = 0.0, count = 0.0;
  for (const LoopSample& s : log) {
    if (s.time_s >= t0 && s.time_s <= t1) sum += s.wheel_momentum_Nms, count += 1.0;
  }
  return sum / count;
}

// The decay rate of one mode of the linear closed loop, measured over [t0, t1] and its exact value:
// the matrix is built with the window's mean logged wheel momentum, because the pitch loop stores the
// y part of the rods' torque in the wheel (h_w drifts from −0.1 to −0.0964 N·m·s in this run) and the
// gyroscopic terms follow the actual h_w while the law's cross-feed σ h uses the configured bias.
struct Decay {
  double measured_1_s, exact_1_s;
};
Decay ModeDecay(const std::vector<LoopSample>& log, const MomentumBiasPointingConfig& law, bool fast, double t0, double t1) {
  const double h_w = MeanWheelMomentum_Nms(log, t0, t1);
  const Eigen::Matrix4d A = RollYawClosedLoopMatrix(kInertia, MeanMotion_rad_s(), h_w, false, law);
  const Eigen::EigenSolver<Eigen::Matrix4d> eig(A);
  // One eigenvalue of the fast (nutation) or the slow (precession) complex pair.
  int k = 0;
  for (int i = 1; i < 4; ++i) {
    const bool faster = std::abs(eig.eigenvalues()(i).imag()) > std::abs(eig.eigenvalues()(k).imag());
    if (faster == fast) k = i;
  }
  return {ModalDecay_1_s(log, eig.eigenvectors().inverse(), k, t0, t1), -eig.eigenvalues()(k).real()};
}

TEST(MomentumBiasLoop, RollYawConvergeAtTheClosedLoopRates) {
  const ScenarioConfig c = LoadScenarioConfig(kAcquisition, {});
  const MomentumBiasPointingConfig law = c.momentum_bias;  // σ = 1e-3 1/s, d = 0.02 N·m·s/rad
  std::vector<std::string> sets = PointingOnly(6000.0);
  sets.insert(sets.end(), {"spacecraft.initial_attitude_deg=[2, 0, 0]", "spacecraft.initial_rate_deg_s=[0, 0, 0]",
                           "output.log_interval_s=1"});
  const std::vector<LoopSample> log = RunLogged(sets);
  // Windows: the nutation from 20 s to 300 s (a decay of e^-2.8), the slow mode from 500 s
  // (nutation gone) to 6000 s.
  const Decay nutation = ModeDecay(log, law, true, 20.0, 300.0);
  const Decay precession = ModeDecay(log, law, false, 500.0, 6000.0);
  ASSERT_GT(nutation.exact_1_s, 0.0);
  ASSERT_GT(precession.exact_1_s, 0.0);
  // Measured: nutation 0.010035 against 0.010077 1/s (0.42 %; a short window over an elliptical
  // mode), precession 0.0012043 against 0.0012038 1/s (0.04 %).
  EXPECT_NEAR(nutation.measured_1_s / nutation.exact_1_s, 1.0, 0.03) << nutation.measured_1_s;
  EXPECT_NEAR(precession.measured_1_s / precession.exact_1_s, 1.0, 0.005) << precession.measured_1_s;
  // The design rates are first order in n/ω_nut and σ/ω_nut (ω_nut = 0.056 rad/s, n = 0.0011 rad/s)
  // and assume h_w = h_b: measured 2.1 % below the nutation design rate and 20 % above σ.
  const MomentumBiasRates design = MomentumBiasDesignRates(law, kInertia);
  EXPECT_NEAR(nutation.measured_1_s / design.nutation_decay_1_s, 1.0, 0.05) << nutation.measured_1_s;
  EXPECT_NEAR(precession.measured_1_s / design.precession_decay_1_s, 1.0, 0.25) << precession.measured_1_s;
  // And the attitude is on nadir at the end: 2° decayed by about e^(−0.0012 · 6000 s) ≈ 7e-4.
  const LoopSample& end = log.back();
  EXPECT_LT(std::hypot(end.attitude_rad[0], end.attitude_rad[2]), 2.0 * kDegToRad * 3e-3);
}

TEST(MomentumBiasAcquisition, ModesEndAtTheReplayedSamplesAndNadirIsHeld) {
  const ScenarioConfig c = LoadScenarioConfig(kAcquisition, {"output.log_interval_s=1"});  // one row per control sample
  ASSERT_EQ(c.ControlPeriod_s(), 1.0);
  std::vector<std::vector<LoopSample>> logs(c.loops.size());
  const RunSummary s =
      RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t l, const LoopSample& x) { logs[l].push_back(x); }));
  for (std::size_t l = 0; l < c.loops.size(); ++l) {
    const std::vector<LoopSample>& log = logs[l];
    // Replay of the four modes' exits with the hold rule: (condition at j, hold in samples).
    const auto detumbled = [](const LoopSample& x) { return x.w_BI_B_rad_s.norm() < 0.3 * kDegToRad; };
    const auto at_bias = [](const LoopSample& x) { return std::fabs(x.wheel_momentum_Nms - kBias_Nms) <= 0.02 * 0.1; };
    const auto captured = [](const LoopSample& x) {
      const double cos_nadir = std::cos(x.attitude_rad[0]) * std::cos(x.attitude_rad[1]);  // z_B · z_O
      return std::acos(std::min(1.0, cos_nadir)) <= 5.0 * kDegToRad && x.w_BO_B_rad_s.norm() < 0.057 * kDegToRad;
    };
    std::vector<long long> exits;
    long long start = 0;
    const auto replay = [&](auto condition, long long hold) {
      long long since = -1;
      // A mode's exit is evaluated from the sample after its start (the start sample is the switch).
      for (long long j = start + 1; j < static_cast<long long>(log.size()); ++j) {
        if (!condition(log[j])) {
          since = -1;
          continue;
        }
        if (since < 0) since = j;
        if (j - since >= hold) return j;
      }
      return -1LL;
    };
    start = -1;  // the first mode is evaluated from sample 0
    for (const auto& [hold, which] : {std::pair{300LL, 0}, std::pair{60LL, 1}, std::pair{600LL, 2}}) {
      const long long j = which == 0 ? replay(detumbled, hold) : which == 1 ? replay(at_bias, hold) : replay(captured, hold);
      ASSERT_GT(j, 0) << c.loops[l].name << " mode " << which << " never ended in the replay";
      exits.push_back(j);
      start = j;
    }
    const std::vector<ModeInterval>& modes = s.loops[l].modes;
    ASSERT_EQ(modes.size(), 4u) << c.loops[l].name;
    for (std::size_t m = 0; m < 3; ++m) EXPECT_EQ(modes[m].end_s, static_cast<double>(exits[m])) << c.loops[l].name << " " << m;
    EXPECT_EQ(s.loops[l].detumble_time_s, static_cast<double>(exits[0]));
    // During the spin-up the wheel turns towards the bias at no more than spin_up.max_torque_Nm.
    for (long long j = exits[0]; j < exits[1]; ++j) EXPECT_LE(std::fabs(log[j].tau_wheel_Nm), 2e-4 * (1 + 1e-12)) << j;
    // The last hour: z_B on nadir (measured ≤ 2e-5°) and the wheel at the bias (the unloading's target).
    for (const LoopSample& x : log) {
      if (x.time_s < c.duration_s - 3600.0) continue;
      const double cos_nadir = std::cos(x.attitude_rad[0]) * std::cos(x.attitude_rad[1]);
      EXPECT_LT(std::acos(std::min(1.0, cos_nadir)), 0.01 * kDegToRad) << c.loops[l].name << " " << x.time_s;
      EXPECT_NEAR(x.wheel_momentum_Nms, kBias_Nms, 1e-4) << c.loops[l].name << " " << x.time_s;
    }
  }
}

}  // namespace
}  // namespace magsim
