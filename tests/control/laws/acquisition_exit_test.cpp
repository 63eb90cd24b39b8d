// Exit predicates of control/laws/acquisition_exit.hpp. Truth sources: the tolerance band written
// out by hand, and the pointing angles of rotations about one axis by a known angle.
#include "control/laws/acquisition_exit.hpp"

#include <gtest/gtest.h>

#include "core/constants.hpp"

namespace magsim {
namespace {

// The predicates alone (their holds are the sequencer's, tests/control/modes/mode_sequencer_test.cpp).
// Truth: the band and the angle written out by hand.
TEST(control_laws_acquisition_exit, SpinUpIsWithinTheToleranceBandOfTheBias) {
  const double h_b = -0.5;  // 5 %: band |h − h_b| ≤ 0.025
  EXPECT_TRUE(SpinUpCondition(0.05, -0.48, h_b));
  EXPECT_TRUE(SpinUpCondition(0.05, -0.52, h_b));
  EXPECT_FALSE(SpinUpCondition(0.05, -0.4749, h_b));
  EXPECT_FALSE(SpinUpCondition(0.05, -0.53, h_b));
  EXPECT_FALSE(SpinUpCondition(0.05, 0.5, h_b));  // the right size, the wrong sign
  // Exact binary values: the band edge itself is inside.
  EXPECT_TRUE(SpinUpCondition(0.25, -1.25, -1.0));
  EXPECT_FALSE(SpinUpCondition(0.25, -1.2500001, -1.0));
}

TEST(control_laws_acquisition_exit, PointingErrorIsTheAngleOfTheNadirAxisOnly) {
  for (double deg : {0.0, 1e-6, 4.0, 90.0, 179.0, 180.0}) {
    const Eigen::Quaterniond tilt(Eigen::AngleAxisd(deg * kDegToRad, Eigen::Vector3d(1, 1, 0).normalized()));
    EXPECT_NEAR(AxisPointingError_rad(tilt, Eigen::Vector3d::UnitZ()), deg * kDegToRad, 1e-14) << deg;
  }
  // A pure yaw leaves the z axis on nadir: capture allows it (yaw is corrected slowly, by precession).
  const double pointing_rad = 5.0 * kDegToRad, rate_rad_s = 0.001;
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(AxisPointingError_rad(yaw, Eigen::Vector3d::UnitZ()), 0.0, 1e-15);
  EXPECT_TRUE(CaptureCondition(pointing_rad, rate_rad_s, yaw, Eigen::Vector3d::Zero()));
  // 4° roll with a rate below 0.001 rad/s: inside; 6° roll or a rate of 0.002 rad/s: outside.
  const Eigen::Quaterniond roll4(Eigen::AngleAxisd(4.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond roll6(Eigen::AngleAxisd(6.0 * kDegToRad, Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(CaptureCondition(pointing_rad, rate_rad_s, roll4, Eigen::Vector3d(0, 5e-4, 0)));
  EXPECT_FALSE(CaptureCondition(pointing_rad, rate_rad_s, roll6, Eigen::Vector3d::Zero()));
  EXPECT_FALSE(CaptureCondition(pointing_rad, rate_rad_s, roll4, Eigen::Vector3d(0, 2e-3, 0)));
}

}  // namespace
}  // namespace magsim
