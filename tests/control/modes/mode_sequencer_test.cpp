// Truth sources: exit samples computed independently of the sequencer:
//  - an exponentially decaying rate w(t) = w0 e^(−t/τ) crosses X at t* = τ ln(w0/X); the first
//    sample below is j0 = floor(t*/T_s) + 1 (t* not on a sample), and the mode must end at
//    j0 + for_s/T_s (the closed form, evaluated here with std::log, not by stepping);
//  - scripted histories with a dip that is too short (the hold restarts), a max_duration exit, and
//    the orbital-frame rate, whose answers are counted by hand in the comments.
#include "control/modes/mode_sequencer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/input_error.hpp"

namespace magsim {
namespace {

ModeSpec Detumble(double below_rad_s, double for_s, RateFrame frame = RateFrame::kInertial) {
  ModeSpec m;
  m.name = "detumble";
  m.law = &LawNamed("bdot");
  m.exit = RateExit{below_rad_s, for_s, frame};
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
    if (seq.Update(j, w, 99.0)) exit = j;
  }
  EXPECT_EQ(exit, expected_exit);
  ASSERT_EQ(seq.history().size(), 2u);
  EXPECT_EQ(seq.history()[0].end_s, static_cast<double>(expected_exit) * kTs);
  EXPECT_EQ(seq.history()[1].start_s, static_cast<double>(expected_exit) * kTs);
  EXPECT_TRUE(std::isnan(seq.history()[1].end_s));
  EXPECT_EQ(seq.active(), 1u);
  // The last mode never ends.
  for (long long j = expected_exit + 1; j < expected_exit + 100; ++j) EXPECT_FALSE(seq.Update(j, 0.0, 0.0));
}

TEST(control_mode_sequencer, ShortDipRestartsTheHold) {
  // T_s = 1 s, hold 3 s. Below at samples 10..12 (held 2 s at 12), above at 13, below from 14 on:
  // held 3 s at sample 17 → exit at 17.
  ModeSequencer seq({Detumble(1.0, 3.0), Point()}, 1.0);
  long long exit = -1;
  for (long long j = 0; j < 40 && exit < 0; ++j) {
    const bool below = (j >= 10 && j <= 12) || j >= 14;
    if (seq.Update(j, below ? 0.5 : 2.0, 0.0)) exit = j;
  }
  EXPECT_EQ(exit, 17);
}

TEST(control_mode_sequencer, ZeroHoldExitsAtFirstSampleBelowAndThresholdIsStrict) {
  ModeSequencer seq({Detumble(1.0, 0.0), Point()}, 1.0);
  EXPECT_FALSE(seq.Update(0, 1.0, 0.0));  // equal to the threshold is not below
  EXPECT_TRUE(seq.Update(1, 0.999, 0.0));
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
    if (seq.Update(j, 1.0, orbital)) exits.push_back(j);
  }
  ASSERT_EQ(exits.size(), 2u);
  EXPECT_EQ(exits[0], 100);
  EXPECT_EQ(exits[1], 107);
  ASSERT_EQ(seq.history().size(), 3u);
  EXPECT_EQ(seq.history()[1].start_s, 50.0);
  EXPECT_EQ(seq.history()[1].end_s, 53.5);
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
