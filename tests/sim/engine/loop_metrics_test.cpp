// The metrics recorder (sim/engine/loop_metrics.hpp) on a constructed error history: every figure
// against values worked out by hand from the history below (the truths are written next to each
// check), plus the stopped-loop rule (nothing final is reported for a loop that never reached the end).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "sim/engine/loop_metrics.hpp"

namespace magsim {
namespace {

constexpr double kTolerance = 0.1;  // rad: the convergence (pointing) tolerance
constexpr double kBand = 0.05;      // rad: the settling band of the older settling_time_s
constexpr double kDt = 1.0;         // s

// One observed step: the command and attitude give the pointing error, h the wheel momentum; the
// actuator side is what Accumulate sees for the step that starts there (none at the final instant).
struct Step {
  Eigen::Vector3d command, attitude;
  double h_wheel;
  Eigen::Vector3d m_commanded, m_applied, tau;
  bool rod_saturated, wheel_saturated;
  std::size_t mode;
};

ActuatorOutput Output(const Step& s) {
  return ActuatorOutput{s.m_applied, 0.25, Eigen::Vector3d::Zero(), s.tau, s.rod_saturated, s.wheel_saturated, 1.0};
}

// t = 0 … 10 s. Pointing error e = max over axes of |wrap(command − attitude)|:
//   t:  0    1    2     3     4          5              6     7     8     9    10
//   e:  0.5  0.3  0.08  0.05  0.2 (yaw)  2π−6.2 (wrap)  0.06  0.03  0.04  0    0.02
// Within 0.1: t = 2, 3, then 5 … 10. First entry t = 2; the last run within it starts at t = 5.
std::vector<Step> History() {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const auto roll = [](double e) { return Eigen::Vector3d(e, 0, 0); };
  std::vector<Step> h;
  const double roll_errors[] = {0.5, 0.3, 0.08, 0.05};
  for (double e : roll_errors) h.push_back({roll(e), zero, 0.1, zero, zero, zero, false, false, 0});
  h.push_back({Eigen::Vector3d(0, 0, -0.2), zero, -0.3, zero, zero, zero, false, false, 0});  // yaw error, |h| = 0.3
  h.push_back({roll(3.1), roll(-3.1), 0.2, zero, zero, zero, false, false, 1});               // wraps to 6.2 − 2π
  for (double e : {0.06, 0.03, 0.04, 0.0, 0.02}) h.push_back({roll(e), zero, 0.2, zero, zero, zero, false, false, 1});
  // Actuators: rods saturated on steps 1, 2, 3 (3 s), the wheel on steps 6, 7 (2 s); the largest
  // commanded component is |−7| at step 2, delivered as −5; torques (1, −2, 0) N·m in mode 0
  // (steps 0 … 4) and (0, 0, 3) N·m in mode 1 (steps 5 … 9).
  for (int k : {1, 2, 3}) h[k].rod_saturated = true;
  for (int k : {6, 7}) h[k].wheel_saturated = true;
  h[2].m_commanded = Eigen::Vector3d(1, 0, -7);
  h[2].m_applied = Eigen::Vector3d(0.5, 0, -5);
  h[3].m_commanded = Eigen::Vector3d(4, 0, 2);
  h[3].m_applied = Eigen::Vector3d(4, 0, 2);
  for (int k = 0; k < 5; ++k) h[k].tau = Eigen::Vector3d(1, -2, 0);
  for (int k = 5; k < 10; ++k) h[k].tau = Eigen::Vector3d(0, 0, 3);
  return h;
}

MetricsRecorder Record(const std::vector<Step>& history, std::size_t steps_flown, bool alive) {
  MetricsRecorder r(kBand, kTolerance);
  r.TrackModes({"first", "second"});
  for (std::size_t k = 0; k < steps_flown; ++k) {
    const Step& s = history[k];
    const double t = static_cast<double>(k) * kDt;
    const Eigen::Vector3d error = r.ObserveAttitude(t, s.command, s.attitude, s.h_wheel);
    if (k + 1 == history.size()) {
      r.RecordFinal(s.attitude, error);
      break;
    }
    EXPECT_TRUE(r.Accumulate(Eigen::Vector3d::Zero(), s.m_commanded, Output(s), false, kDt, s.mode));
  }
  if (!alive) r.metrics.stopped_at_s = static_cast<double>(steps_flown) * kDt;
  r.Finish(0.2, static_cast<double>(history.size() - 1) * kDt, kDt, alive);
  return r;
}

TEST(LoopMetrics, HandComputedFiguresOfAConstructedHistory) {
  const LoopMetrics m = Record(History(), History().size(), true).metrics;
  const double wrapped = 2.0 * kPi - 6.2;  // |wrap(3.1 − (−3.1))| = 2π − 6.2 ≈ 0.0832
  EXPECT_DOUBLE_EQ(m.settle_time_s, 5.0);                  // the last run within 0.1 starts at t = 5
  EXPECT_TRUE(m.converged);                                // converged = settled
  EXPECT_DOUBLE_EQ(m.time_in_tolerance_fraction, 8.0 / 9.0);  // t = 2 … 10: 9 steps, 8 within (all but t = 4)
  EXPECT_DOUBLE_EQ(m.max_error_after_settle_rad, wrapped);   // max(2π−6.2, .06, .03, .04, 0, .02)
  // sqrt(((2π−6.2)² + .06² + .03² + .04² + 0² + .02²) / 6) = sqrt(((2π−6.2)² + 0.0065) / 6)
  EXPECT_NEAR(m.rms_error_after_settle_rad, std::sqrt((wrapped * wrapped + 0.0065) / 6.0), 1e-15);
  EXPECT_DOUBLE_EQ(m.settling_time_s, 7.0);  // the older figure: last e > 0.05 at t = 6, plus one step
  EXPECT_DOUBLE_EQ(m.peak_dipole_commanded_Am2, 7.0);
  EXPECT_DOUBLE_EQ(m.peak_dipole_applied_Am2, 5.0);
  EXPECT_DOUBLE_EQ(m.max_dipole_Am2, 5.0);
  EXPECT_DOUBLE_EQ(m.peak_wheel_momentum_Nms, 0.3);      // |−0.3| at t = 4
  EXPECT_DOUBLE_EQ(m.rod_saturated_time_s, 3.0);
  EXPECT_DOUBLE_EQ(m.wheel_saturated_time_s, 2.0);
  EXPECT_TRUE(std::isnan(m.stopped_at_s));
  ASSERT_EQ(m.mode_efforts.size(), 2u);
  // Mode "first": 5 steps of |τ| = (1, 2, 0); "second": 5 steps of (0, 0, 3); wheel 0.25 N·m each step.
  EXPECT_EQ(m.mode_efforts[0].mode, "first");
  EXPECT_EQ(m.mode_efforts[0].effort_applied_Nms, Eigen::Vector3d(5, 10, 0));
  EXPECT_EQ(m.mode_efforts[1].effort_applied_Nms, Eigen::Vector3d(0, 0, 15));
  EXPECT_DOUBLE_EQ(m.mode_efforts[0].active_time_s, 5.0);
  EXPECT_DOUBLE_EQ(m.mode_efforts[1].wheel_effort_Nms, 1.25);
  // Dipole effort: |m| sums 5.5 (step 2) and 6 (step 3), both in mode "first"; energy 25.25 + 20.
  EXPECT_DOUBLE_EQ(m.mode_efforts[0].dipole_effort_Am2s, 11.5);
  EXPECT_DOUBLE_EQ(m.mode_efforts[0].dipole_energy_A2m4s, 45.25);
  EXPECT_DOUBLE_EQ(m.mode_efforts[1].dipole_effort_Am2s, 0.0);
  // Invariant: the modes' integrals add up to the run's.
  EXPECT_EQ(m.mode_efforts[0].effort_applied_Nms + m.mode_efforts[1].effort_applied_Nms, m.effort_applied_Nms);
  EXPECT_DOUBLE_EQ(m.mode_efforts[0].dipole_effort_Am2s + m.mode_efforts[1].dipole_effort_Am2s, m.dipole_effort_Am2s);
}

// A history that ends outside the tolerance never settled: settle time and the after-settle figures
// do not exist, the fraction still does (from the first entry on).
TEST(LoopMetrics, EndingOutsideTheToleranceIsNotSettled) {
  std::vector<Step> h = History();
  h.back().command = Eigen::Vector3d(0, 0.15, 0);  // t = 10: e = 0.15
  const LoopMetrics m = Record(h, h.size(), true).metrics;
  EXPECT_FALSE(m.converged);
  EXPECT_TRUE(std::isnan(m.settle_time_s));
  EXPECT_TRUE(std::isnan(m.max_error_after_settle_rad));
  EXPECT_TRUE(std::isnan(m.rms_error_after_settle_rad));
  EXPECT_DOUBLE_EQ(m.time_in_tolerance_fraction, 7.0 / 9.0);  // t = 4 and t = 10 outside
}

// A loop stopped at t = 6 never reached the end: its final values and every figure that needs the end
// are NaN (null in the outputs), what it measured on the way (peaks, saturation) stays.
TEST(LoopMetrics, AStoppedLoopReportsNothingFinal) {
  const LoopMetrics m = Record(History(), 6, false).metrics;
  EXPECT_DOUBLE_EQ(m.stopped_at_s, 6.0);
  EXPECT_FALSE(m.converged);
  for (double v : m.final_attitude_rad) EXPECT_TRUE(std::isnan(v));
  for (double v : m.final_error_rad) EXPECT_TRUE(std::isnan(v));
  EXPECT_TRUE(std::isnan(m.final_wheel_momentum_Nms));
  EXPECT_TRUE(std::isnan(m.settle_time_s));
  EXPECT_TRUE(std::isnan(m.settling_time_s));
  EXPECT_TRUE(std::isnan(m.time_in_tolerance_fraction));
  EXPECT_DOUBLE_EQ(m.peak_dipole_commanded_Am2, 7.0);
  EXPECT_DOUBLE_EQ(m.rod_saturated_time_s, 3.0);
}

}  // namespace
}  // namespace magsim
