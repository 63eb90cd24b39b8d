// Exit predicates of control/laws/acquisition_exit.hpp on constructed histories.
// Truth sources: the histories are built so that the exit sample follows by hand from the rule
// "true at every sample j0 … j and j − j0 ≥ hold/T_s" (stated with each case); pointing angles of
// rotations about one axis by a known angle.
#include "control/laws/acquisition_exit.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "validate_message.hpp"

namespace magsim {
namespace {

// The first sample at which the counter reports "held", or −1.
template <class Condition>
long long FirstExit(HoldCounter counter, int samples, Condition condition) {
  for (int j = 0; j < samples; ++j) {
    if (counter.Update(condition(j))) return j;
  }
  return -1;
}

TEST(control_laws_acquisition_exit, DetumbleExitsAfterTheRateHasStayedLowForTheHold) {
  AcquisitionExitConfig c;  // 0.005 rad/s for 600 s
  c.detumbled_hold_s = 60.0;
  // T_s = 1 s. |w| = 0.01 until j = 99, 0.004 for j = 100 … 149 (50 s, shorter than the hold),
  // 0.006 at j = 150 (resets), 0.004 from j = 151: held from j0 = 151, exit at 151 + 60 = 211.
  const auto rate = [](int j) {
    const double w = j < 100 ? 0.01 : j < 150 ? 0.004 : j == 150 ? 0.006 : 0.004;
    return Eigen::Vector3d(w * 0.6, -w * 0.8, 0.0);  // |w| as stated
  };
  EXPECT_EQ(FirstExit(HoldCounter(c.detumbled_hold_s, 1.0), 400, [&](int j) { return DetumbleCondition(c, rate(j)); }),
            211);
  // Hold 0: the first sample below.
  EXPECT_EQ(FirstExit(HoldCounter(0.0, 1.0), 400, [&](int j) { return DetumbleCondition(c, rate(j)); }), 100);
  // T_s = 0.5 s: the 60 s hold is 120 samples: from j0 = 151, exit at 271.
  EXPECT_EQ(FirstExit(HoldCounter(60.0, 0.5), 400, [&](int j) { return DetumbleCondition(c, rate(j)); }), 271);
  // Exactly at the threshold is not below.
  EXPECT_FALSE(DetumbleCondition(c, Eigen::Vector3d(c.detumbled_rate_rad_s, 0.0, 0.0)));
}

TEST(control_laws_acquisition_exit, SpinUpExitsWhenTheWheelStaysWithinFivePercent) {
  AcquisitionExitConfig c;  // 5 %, 60 s
  const double h_b = -0.5;  // band |h − h_b| ≤ 0.025
  // h_j = −0.01 j until −0.6 (overshoot), then back to −0.51: inside from j = 48 (−0.48; −0.47 at
  // j = 47 is 0.03 out) to j = 52 (−0.52), out from j = 53 (−0.53) to the end of the overshoot
  // (j = 60, −0.6), back at −0.51 from j = 61 on: held from j0 = 61, exit at 61 + 10 = 71 (hold 10 s).
  c.wheel_hold_s = 10.0;
  const auto h = [](int j) { return j <= 60 ? -0.01 * j : -0.51; };
  EXPECT_EQ(FirstExit(HoldCounter(c.wheel_hold_s, 1.0), 200, [&](int j) { return SpinUpCondition(c, h(j), h_b); }), 71);
  EXPECT_FALSE(SpinUpCondition(c, -0.4749, h_b));
  c.wheel_tolerance_fraction = 0.25;  // exact binary values: the band edge itself is inside
  EXPECT_TRUE(SpinUpCondition(c, -1.25, -1.0));
  EXPECT_FALSE(SpinUpCondition(c, -1.2500001, -1.0));
}

TEST(control_laws_acquisition_exit, PointingErrorIsTheAngleOfTheNadirAxisOnly) {
  for (double deg : {0.0, 1e-6, 4.0, 90.0, 179.0, 180.0}) {
    const Eigen::Quaterniond tilt(Eigen::AngleAxisd(deg * kDegToRad, Eigen::Vector3d(1, 1, 0).normalized()));
    EXPECT_NEAR(AxisPointingError_rad(tilt, Eigen::Vector3d::UnitZ()), deg * kDegToRad, 1e-14) << deg;
  }
  // A pure yaw leaves the z axis on nadir: capture allows it (yaw is corrected slowly, by precession).
  AcquisitionExitConfig c;
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(AxisPointingError_rad(yaw, Eigen::Vector3d::UnitZ()), 0.0, 1e-15);
  EXPECT_TRUE(CaptureCondition(c, yaw, Eigen::Vector3d::Zero()));
  // 4° roll with a rate below 0.001 rad/s: inside; 6° roll or a rate of 0.002 rad/s: outside.
  const Eigen::Quaterniond roll4(Eigen::AngleAxisd(4.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond roll6(Eigen::AngleAxisd(6.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(CaptureCondition(c, roll4, Eigen::Vector3d(0, 5e-4, 0)));
  EXPECT_FALSE(CaptureCondition(c, roll6, Eigen::Vector3d::Zero()));
  EXPECT_FALSE(CaptureCondition(c, roll4, Eigen::Vector3d(0, 2e-3, 0)));
}

TEST(control_laws_acquisition_exit, CaptureNeedsBothConditionsHeldTogether) {
  AcquisitionExitConfig c;
  c.capture_hold_s = 5.0;
  // Pointing is good from j = 10; the rate is good from j = 20 except j = 23: held from j0 = 24,
  // exit at 24 + 5 = 29.
  const auto good_pointing = [](int j) { return j >= 10; };
  const auto good_rate = [](int j) { return j >= 20 && j != 23; };
  const Eigen::Quaterniond on(Eigen::AngleAxisd(1.0 * kDegToRad, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond off(Eigen::AngleAxisd(30.0 * kDegToRad, Eigen::Vector3d::UnitY()));
  const auto condition = [&](int j) {
    return CaptureCondition(c, good_pointing(j) ? on : off, Eigen::Vector3d(good_rate(j) ? 1e-4 : 1e-2, 0, 0));
  };
  EXPECT_EQ(FirstExit(HoldCounter(c.capture_hold_s, 1.0), 100, condition), 29);
}

TEST(control_laws_acquisition_exit, ConfigAndCounterAreValidatedWithTheFieldNamed) {
  using laws_test::NamesField;
  const auto message = [](const AcquisitionExitConfig& c) { return laws_test::ValidateMessage(c); };
  EXPECT_EQ(message(AcquisitionExitConfig{}), "accepted");
  AcquisitionExitConfig c;
  c.wheel_tolerance_fraction = 0.0;
  EXPECT_EQ(message(c), "wheel_tolerance_fraction: must be in (0, 0.5]");
  c = AcquisitionExitConfig{};
  c.capture_hold_s = -1.0;
  EXPECT_EQ(message(c), "capture_hold_s: must be in [0, 1e5]");
  c = AcquisitionExitConfig{};
  c.detumbled_rate_rad_s = std::nan("");
  EXPECT_TRUE(NamesField(message(c), "detumbled_rate_rad_s"));
  EXPECT_THROW(HoldCounter(10.0, 0.0), InputError);
}

}  // namespace
}  // namespace magsim
