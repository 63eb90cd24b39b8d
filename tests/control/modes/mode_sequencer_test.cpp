// Truth sources: exit samples computed independently of the sequencer:
//  - an exponentially decaying rate w(t) = w0 e^(−t/τ) crosses X at t* = τ ln(w0/X); the first
//    sample below is j0 = floor(t*/T_s) + 1 (t* not on a sample), and the mode must end at
//    j0 + for_s/T_s (the closed form, evaluated here with std::log, not by stepping);
//  - scripted histories with a dip that is too short (the hold restarts), a max_duration exit, and
//    the orbital-frame rate, whose answers are counted by hand in the comments;
//  - the acquisition exits on constructed histories: a wheel spinning up as h_w = h_b (1 − e^(−t/τ))
//    reaches |h_w − h_b| ≤ f |h_b| at t* = τ ln(1/f), and a roll angle φ0 e^(−t/τ) (z_B off nadir by
//    exactly |φ|) reaches the capture angle p at t* = τ ln(φ0/p); in both the first sample is
//    floor(t*/T_s) + 1 and the exit that plus for_s/T_s (closed forms, std::log, not stepping).
#include "control/modes/mode_sequencer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

ModeSpec Detumble(double below_rad_s, double for_s, RateFrame frame = RateFrame::kInertial) {
  ModeSpec m;
  m.name = "detumble";
  m.law = &LawNamed("bdot");
  m.exit.emplace();
  m.exit->rate_below_rad_s = below_rad_s;
  m.exit->for_s = for_s;
  m.exit->frame = frame;
  return m;
}

// A measurement whose rates have the magnitudes |w_BI_B| and |w_BO_B| [rad/s] (along x).
Measurement Rates(double inertial_rad_s, double orbital_rad_s) {
  Measurement m;
  m.w_BI_B_rad_s.x() = inertial_rad_s;
  m.w_BO_B_rad_s.x() = orbital_rad_s;
  return m;
}

ModeSpec Point() {
  ModeSpec m;
  m.name = "point";
  return m;
}

TEST(control_mode_sequencer, ExitAtClosedFormSampleForDecayingRate) {
  constexpr double kTs = 0.5, kW0 = 0.2, kTau = 300.0, kX = 0.01, kHold = 120.0;
  ModeSequencer seq({Detumble(kX, kHold), Point()}, kTs);
  const double t_cross = kTau * std::log(kW0 / kX);               // 898.72… s, between samples
  const long long j0 = static_cast<long long>(std::floor(t_cross / kTs)) + 1;  // first sample below
  const long long expected_exit = j0 + static_cast<long long>(kHold / kTs);
  long long exit = -1;
  for (long long j = 0; j < 10000 && exit < 0; ++j) {
    const double w = kW0 * std::exp(-static_cast<double>(j) * kTs / kTau);
    if (seq.Update(j, Rates(w, 99.0))) exit = j;
  }
  EXPECT_EQ(exit, expected_exit);
  ASSERT_EQ(seq.history().size(), 2u);
  EXPECT_EQ(seq.history()[0].end_s, static_cast<double>(expected_exit) * kTs);
  EXPECT_EQ(seq.history()[1].start_s, static_cast<double>(expected_exit) * kTs);
  EXPECT_TRUE(std::isnan(seq.history()[1].end_s));
  EXPECT_EQ(seq.active(), 1u);
  // The last mode never ends.
  for (long long j = expected_exit + 1; j < expected_exit + 100; ++j) EXPECT_FALSE(seq.Update(j, Rates(0.0, 0.0)));
}

TEST(control_mode_sequencer, ShortDipRestartsTheHold) {
  // T_s = 1 s, hold 3 s. Below at samples 10..12 (held 2 s at 12), above at 13, below from 14 on:
  // held 3 s at sample 17 → exit at 17.
  ModeSequencer seq({Detumble(1.0, 3.0), Point()}, 1.0);
  long long exit = -1;
  for (long long j = 0; j < 40 && exit < 0; ++j) {
    const bool below = (j >= 10 && j <= 12) || j >= 14;
    if (seq.Update(j, Rates(below ? 0.5 : 2.0, 0.0))) exit = j;
  }
  EXPECT_EQ(exit, 17);
}

TEST(control_mode_sequencer, ZeroHoldExitsAtFirstSampleBelowAndThresholdIsStrict) {
  ModeSequencer seq({Detumble(1.0, 0.0), Point()}, 1.0);
  EXPECT_FALSE(seq.Update(0, Rates(1.0, 0.0)));  // equal to the threshold is not below
  EXPECT_TRUE(seq.Update(1, Rates(0.999, 0.0)));
}

TEST(control_mode_sequencer, MaxDurationAndChainOfThree) {
  // detumble never gets below; it times out after 50 s = 100 samples at 0.5 s (exit at j = 100);
  // the second mode (orbital frame, hold 2 s = 4 samples) sees its orbital rate below from j = 103:
  // exit at 107; the third is final.
  ModeSpec first = Detumble(1e-9, 0.0);
  first.max_duration_s = 50.0;
  ModeSpec second = Detumble(0.1, 2.0, RateFrame::kOrbital);
  second.name = "settle";
  ModeSequencer seq({first, second, Point()}, 0.5);
  std::vector<long long> exits;
  for (long long j = 0; j < 300; ++j) {
    const double orbital = j >= 103 ? 0.05 : 1.0;
    if (seq.Update(j, Rates(1.0, orbital))) exits.push_back(j);
  }
  ASSERT_EQ(exits.size(), 2u);
  EXPECT_EQ(exits[0], 100);
  EXPECT_EQ(exits[1], 107);
  ASSERT_EQ(seq.history().size(), 3u);
  EXPECT_EQ(seq.history()[1].start_s, 50.0);
  EXPECT_EQ(seq.history()[1].end_s, 53.5);
}

ModeSpec SpinUp(double tolerance_fraction, double for_s) {
  ModeSpec m;
  m.name = "spin_up";
  m.law = &LawNamed("spin_up");
  m.exit.emplace();
  m.exit->wheel_at_bias.emplace();
  m.exit->wheel_at_bias->tolerance_fraction = tolerance_fraction;
  m.exit->wheel_at_bias->for_s = for_s;
  return m;
}

ModeSpec Capture(double pointing_rad, double rate_rad_s, double for_s) {
  ModeSpec m;
  m.name = "capture";
  m.law = &LawNamed("momentum_bias");
  m.exit.emplace();
  m.exit->nadir_captured.emplace();
  m.exit->nadir_captured->pointing_rad = pointing_rad;
  m.exit->nadir_captured->rate_below_rad_s = rate_rad_s;
  m.exit->nadir_captured->for_s = for_s;
  return m;
}

TEST(control_mode_sequencer, WheelAtBiasEndsAtTheClosedFormSample) {
  constexpr double kTs = 0.5, kBias = -0.4, kTau = 100.0, kFraction = 0.05, kHold = 60.0;
  ModeSequencer seq({SpinUp(kFraction, kHold), Point()}, kTs, kBias);
  const double t_star = kTau * std::log(1.0 / kFraction);  // 299.57… s, between samples
  const long long j0 = static_cast<long long>(std::floor(t_star / kTs)) + 1;
  const long long expected = j0 + static_cast<long long>(kHold / kTs);
  long long exit = -1;
  Measurement m;
  // The rates never matter for this exit: they stay far above any rate threshold.
  m.w_BI_B_rad_s = Eigen::Vector3d(1.0, 1.0, 1.0);
  for (long long j = 0; j < 5000 && exit < 0; ++j) {
    m.wheel_momentum_Nms = kBias * (1.0 - std::exp(-static_cast<double>(j) * kTs / kTau));
    if (seq.Update(j, m)) exit = j;
  }
  EXPECT_EQ(exit, expected);
  EXPECT_EQ(seq.history()[0].end_s, static_cast<double>(expected) * kTs);
}

TEST(control_mode_sequencer, WheelAtBiasHoldRestartsWhenTheWheelLeavesTheBand) {
  // T_s = 1 s, hold 3 s, bias −1, band ±0.1: inside at 5..6, outside at 7 (overshoot to −1.2),
  // inside from 8 on → held 3 s at sample 11.
  ModeSequencer seq({SpinUp(0.1, 3.0), Point()}, 1.0, -1.0);
  long long exit = -1;
  Measurement m;
  for (long long j = 0; j < 40 && exit < 0; ++j) {
    m.wheel_momentum_Nms = j < 5 ? -0.5 : j == 7 ? -1.2 : -0.95;
    if (seq.Update(j, m)) exit = j;
  }
  EXPECT_EQ(exit, 11);
}

TEST(control_mode_sequencer, NadirCapturedEndsAtTheClosedFormSampleAndNeedsTheRateToo) {
  constexpr double kTs = 1.0, kPhi0 = 0.5, kTau = 400.0, kPointing = 5.0 * kDegToRad, kRate = 1e-3, kHold = 100.0;
  ModeSequencer seq({Capture(kPointing, kRate, kHold), Point()}, kTs);
  // A pure roll φ tilts z_B from nadir by exactly |φ|; yaw leaves z_B on nadir (not asked for).
  const double t_star = kTau * std::log(kPhi0 / kPointing);  // 697.1… s
  const long long j0 = static_cast<long long>(std::floor(t_star / kTs)) + 1;
  // The rate is above the threshold at samples j0 + 10 … j0 + 19: the hold starts again at j0 + 20.
  const long long expected = j0 + 20 + static_cast<long long>(kHold / kTs);
  long long exit = -1;
  Measurement m;
  for (long long j = 0; j < 5000 && exit < 0; ++j) {
    const double phi = kPhi0 * std::exp(-static_cast<double>(j) * kTs / kTau);
    m.attitude_est_rad = Eigen::Vector3d(phi, 0.0, 0.7);
    const bool spike = j >= j0 + 10 && j < j0 + 20;
    m.w_BO_B_rad_s = Eigen::Vector3d(0.0, 0.0, spike ? 2.0 * kRate : 0.5 * kRate);
    if (seq.Update(j, m)) exit = j;
  }
  EXPECT_EQ(exit, expected);
}

TEST(control_mode_sequencer, RateExitReadsTheNormOfTheMeasuredRate) {
  // The same scripted history as full rate vectors and as their norms alone ends the mode at the
  // same sample.
  ModeSequencer a({Detumble(0.1, 5.0, RateFrame::kOrbital), Point()}, 1.0);
  ModeSequencer b({Detumble(0.1, 5.0, RateFrame::kOrbital), Point()}, 1.0);
  long long exit_a = -1, exit_b = -1;
  for (long long j = 0; j < 100; ++j) {
    Measurement m;
    m.w_BI_B_rad_s = Eigen::Vector3d(0.3, 0.0, 0.4);                    // |w_BI| = 0.5
    m.w_BO_B_rad_s = Eigen::Vector3d(0.0, j < 20 ? 0.2 : 0.06, 0.08);   // |w_BO| 0.215 → 0.1 (not below) …
    if (j >= 30) m.w_BO_B_rad_s = Eigen::Vector3d(0.0, 0.06, 0.0);     // … below from 30
    if (exit_a < 0 && a.Update(j, m)) exit_a = j;
    if (exit_b < 0 && b.Update(j, Rates(m.w_BI_B_rad_s.norm(), m.w_BO_B_rad_s.norm()))) exit_b = j;
  }
  EXPECT_EQ(exit_a, 35);  // counted: below at 30 … 35, held 5 s at 35
  EXPECT_EQ(exit_b, 35);
}

TEST(control_mode_sequencer, WheelAtBiasNeedsANegativeBias) {
  EXPECT_THROW(ModeSequencer({SpinUp(0.05, 1.0), Point()}, 1.0), InputError);  // no bias given
  EXPECT_NO_THROW(ModeSequencer({SpinUp(0.05, 1.0), Point()}, 1.0, -0.1));
}

TEST(control_mode_sequencer, RejectsDurationsOffTheSampleGrid) {
  EXPECT_THROW(ModeSequencer({Detumble(1.0, 0.3), Point()}, 0.5), InputError);
  ModeSpec m = Point();
  m.max_duration_s = 0.7;
  EXPECT_THROW(ModeSequencer({m, Point()}, 0.5), InputError);
  EXPECT_THROW(ModeSequencer({}, 0.5), InputError);
}

}  // namespace
}  // namespace magsim
