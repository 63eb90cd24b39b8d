// Truth sources: hand computations of k* = 2 n (1 + sin ξ_m) J_min (Avanzini & Giulietti 2012),
// done outside the code (Python float arithmetic of the same closed forms, digits quoted below):
//  - n for a 500 km circular orbit: sqrt(3.986004418e14 / 6878137³) = 1.1067834463e-3 rad/s;
//  - an axial dipole (g11 = h11 = 0) and inclination 97.4°: ξ_m = 180° − 97.4° = 82.6°,
//    k* = 2 · 1.1067834463e-3 · (1 + sin 82.6°) · 20 = 0.0881739469 N·m·s;
//  - IGRF-12's 2015 degree-1 terms (g10, g11, h11) = (−29442.0, −1501.0, 4797.1) nT, orbit normal of
//    i = 97.4°, Ω = 0: ĥ = (0, −sin i, cos i); axis = (−0.0502545, 0.1606101, −0.9857377),
//    ĥ·axis = −0.0323137, ξ_m = 88.148238°, k* = 0.0885195561 N·m·s (J_min = 20 kg·m²).
#include "control/laws/bdot_gain.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace magsim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kN500_rad_s = 1.1067834463e-3;

TEST(control_bdot_gain, AxialDipoleSunSynchronousByHand) {
  const double i = 97.4 * kDeg;
  const Eigen::Vector3d h(0.0, -std::sin(i), std::cos(i));
  const double xi = OrbitToMagneticEquatorAngle_rad(h, DipoleAxis_E(-29442.0, 0.0, 0.0));
  EXPECT_NEAR(xi / kDeg, 82.6, 1e-12);
  EXPECT_NEAR(AvanziniGiuliettiGain_Nms(kN500_rad_s, 20.0, xi), 0.0881739469, 1e-10);
}

TEST(control_bdot_gain, TiltedIgrfDipoleByHand) {
  const double i = 97.4 * kDeg;
  const Eigen::Vector3d h(0.0, -std::sin(i), std::cos(i));
  const Eigen::Vector3d axis = DipoleAxis_E(-29442.0, -1501.0, 4797.1);
  EXPECT_NEAR(axis.x(), -0.0502545, 1e-7);
  EXPECT_NEAR(axis.y(), 0.1606101, 1e-7);
  EXPECT_NEAR(axis.z(), -0.9857377, 1e-7);
  const double xi = OrbitToMagneticEquatorAngle_rad(h, axis);
  EXPECT_NEAR(xi / kDeg, 88.148238, 1e-6);
  EXPECT_NEAR(AvanziniGiuliettiGain_Nms(kN500_rad_s, 20.0, xi), 0.0885195561, 1e-10);
}

TEST(control_bdot_gain, AngleIsBetweenLinesAndJminIsTheSmallestEigenvalue) {
  // Equatorial orbit around an axial dipole: ξ_m = 0 whichever way either vector points.
  EXPECT_NEAR(OrbitToMagneticEquatorAngle_rad({0, 0, 1}, {0, 0, -1}), 0.0, 1e-15);
  EXPECT_NEAR(OrbitToMagneticEquatorAngle_rad({0, 0, 2}, {0, 0, 3}), 0.0, 1e-15);
  // Polar orbit normal ⊥ axis: 90°.
  EXPECT_NEAR(OrbitToMagneticEquatorAngle_rad({1, 0, 0}, {0, 0, 1}), 90.0 * kDeg, 1e-15);
  // The paper's (30, 40, 20) rotated off the axes: J_min = 20.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_NEAR(SmallestPrincipalInertia_kgm2(R * Eigen::Vector3d(30, 40, 20).asDiagonal() * R.transpose()), 20.0, 1e-12);
}

}  // namespace
}  // namespace magsim
