// Truth sources: the closed-form J2 secular nodal rate Ω̇ = −(3/2) n J2 (R_e/a)² cos i for e = 0 (e.g.
// Vallado, Fundamentals of Astrodynamics and Applications, ch. 9) re-evaluated here with literal
// constants; widely published values (500 km SSO inclination ≈ 97.4°, 500 km period ≈ 94.6 min, ISS
// nodal regression ≈ −5.0 °/day at 400 km and 51.6°); Kepler's third law; the paper's Eq. 20 matrix;
// hand-computed LVLH axes; invariants (|r| constant, orthonormality, v = dr/dt by finite difference).
#include "orbits/orbit.hpp"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

constexpr double kDay_s = 86400.0;
// Rotation matrices from a few sin/cos and cross products: a few ulp.
constexpr double kTolRotation = 1e-14;
// Positions ~7e6 m evaluated with relative round-off ~1e-16: 1e-8 m is ~10 ulp of the radius.
constexpr double kTolPosition_m = 1e-8;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

TEST(dynamics_orbit, SunSynchronousInclinationAt500km) {
  // Independent evaluation with literal docs/conventions.md constants (not the library's).
  const double a_m = 6378137.0 + 500e3;
  const double n_rad_s = std::sqrt(3.986004418e14 / (a_m * a_m * a_m));
  const double required_rate_rad_s = 2.0 * kPi / (365.2421897 * kDay_s);
  const double cos_i = -required_rate_rad_s / (1.5 * n_rad_s * 1.08262668e-3 * std::pow(6378137.0 / a_m, 2));
  const double expected_rad = std::acos(cos_i);
  const double inclination_rad = SunSynchronousInclination_rad(500e3);
  EXPECT_NEAR(inclination_rad, expected_rad, 1e-13);
  // Widely published value for a 500 km circular SSO: 97.4°.
  EXPECT_NEAR(inclination_rad * kRadToDeg, 97.40, 0.02);

  // The orbit built with it drifts at exactly one revolution per tropical year, eastward (Ω̇ > 0).
  const CircularOrbit orbit({500e3, inclination_rad, 0.0, 0.0, true});
  EXPECT_NEAR(orbit.raan_rate_rad_s() / required_rate_rad_s, 1.0, 1e-13);
}

TEST(dynamics_orbit, RejectsBadAltitudes) {
  EXPECT_THROW(SunSynchronousInclination_rad(0.0), InputError);
  EXPECT_THROW(SunSynchronousInclination_rad(7000e3), InputError);  // no SSO that high (limit ≈ 5 974 km)
  EXPECT_NO_THROW(SunSynchronousInclination_rad(5000e3));
  EXPECT_THROW(CircularOrbit({-1.0, 0.0, 0.0, 0.0, false}), InputError);
  EXPECT_THROW(CircularOrbit({500e3, std::nan(""), 0.0, 0.0, false}), InputError);
}

TEST(dynamics_orbit, PeriodFollowsKeplersThirdLaw) {
  const CircularOrbit orbit({500e3, 1.0, 0.0, 0.0, false});
  const double a_m = 6878137.0;
  EXPECT_DOUBLE_EQ(orbit.radius_m(), a_m);
  const double period_s = 2.0 * kPi * std::sqrt(a_m * a_m * a_m / kEarthMu_m3_s2);
  EXPECT_NEAR(2.0 * kPi / orbit.mean_motion_rad_s(), period_s, 1e-9 * period_s);
  EXPECT_NEAR(period_s / 60.0, 94.6, 0.05);  // published 500 km period: 94.6 min
  // After exactly one period the spacecraft is back where it started.
  EXPECT_LT((orbit.At(period_s).r_I_m - orbit.At(0.0).r_I_m).norm(), 1e-6);
}

TEST(dynamics_orbit, RadiusSpeedAndVelocityAreConsistent) {
  const CircularOrbit orbit({700e3, 1.2, 0.4, 0.3, true});
  const double speed_m_s = orbit.radius_m() * orbit.mean_motion_rad_s();
  for (double t_s = 0.0; t_s <= 20000.0; t_s += 1234.5) {
    const CircularOrbit::State s = orbit.At(t_s);
    EXPECT_NEAR(s.r_I_m.norm(), orbit.radius_m(), kTolPosition_m);
    // |v| = n r up to the nodal-drift term Ω̇ |ẑ × r| ≤ 2e-7 · 7e6 m/s ≈ 1.5 m/s.
    EXPECT_NEAR(s.v_I_m_s.norm(), speed_m_s, 2.0);
    // v = dr/dt: central difference, truncation |r| n³ h² / 6 ≈ 1.5e-7 m/s at h = 0.01 s; round-off:
    // sin/cos of u ≤ 25 rad err by ~ulp(25) ≈ 4e-15, i.e. ~3e-8 m of position, /(2h) ≈ 1.5e-6 m/s.
    // 5e-6 m/s still resolves the nodal-drift term Ω̇ ẑ × r (≈ 1 m/s) by six orders of magnitude.
    constexpr double kStep_s = 0.01;
    const Eigen::Vector3d v_fd = (orbit.At(t_s + kStep_s).r_I_m - orbit.At(t_s - kStep_s).r_I_m) / (2.0 * kStep_s);
    EXPECT_LT((v_fd - s.v_I_m_s).norm(), 5e-6);
    EXPECT_NEAR(s.arg_latitude_rad, 0.3 + orbit.mean_motion_rad_s() * t_s, 1e-12);
    EXPECT_NEAR(s.raan_rad, 0.4 + orbit.raan_rate_rad_s() * t_s, 1e-15);
  }
}

TEST(dynamics_orbit, HandComputedLvlhForEquatorialOrbit) {
  // i = 0, Ω = 0, u = 0: r along +x_I, v along +y_I, ĥ = +z_I. Then z_O = −x_I, y_O = −z_I and
  // x_O = y_O × z_O = (−z) × (−x) = +y_I.
  const CircularOrbit orbit({500e3, 0.0, 0.0, 0.0, false});
  const CircularOrbit::State s = orbit.At(0.0);
  EXPECT_LT((s.r_I_m - Eigen::Vector3d(orbit.radius_m(), 0, 0)).norm(), kTolPosition_m);
  EXPECT_GT(s.v_I_m_s.y(), 7000.0);
  const Eigen::Matrix3d R = R_OI(s.r_I_m, s.v_I_m_s);
  EXPECT_LT((R.row(0).transpose() - Eigen::Vector3d::UnitY()).norm(), kTolRotation);   // x_O
  EXPECT_LT((R.row(1).transpose() + Eigen::Vector3d::UnitZ()).norm(), kTolRotation);   // y_O
  EXPECT_LT((R.row(2).transpose() + Eigen::Vector3d::UnitX()).norm(), kTolRotation);   // z_O
  // The nadir direction expressed in O is +z_O.
  EXPECT_LT((R * (-s.r_I_m.normalized()) - Eigen::Vector3d::UnitZ()).norm(), kTolRotation);
}

TEST(dynamics_orbit, PolarOrbitPositionPinsInclinationSign) {
  // i = 90°, Ω = 0, u = 90°: R3(0) R1(−90°) (0, 1, 0) = (0, 0, 1): over the north pole, and the
  // ascending node is +x_I, so the orbit normal is −y_I.
  const CircularOrbit orbit({500e3, kPi / 2.0, 0.0, kPi / 2.0, false});
  const CircularOrbit::State s = orbit.At(0.0);
  EXPECT_LT((s.r_I_m / orbit.radius_m() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((s.r_I_m.cross(s.v_I_m_s).normalized() + Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(dynamics_orbit, R_OI_MatchesPaperEq20AndIsOrthonormal) {
  // Paper Eq. 20 rows (Θ = u). The printed first term of B_x^O reads (−sΘcΩ − cΩ ci sΩ); the second
  // cΩ is a typo for cΘ (with it the row is not a unit vector), corrected here.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi), inclination(0.0, kPi);
  for (int trial = 0; trial < 1000; ++trial) {
    const double i = inclination(rng), raan = angle(rng), u = angle(rng);
    const CircularOrbit orbit({500e3, i, raan, u, false});
    const CircularOrbit::State s = orbit.At(0.0);
    const Eigen::Matrix3d R = R_OI(s.r_I_m, s.v_I_m_s);
    const double sT = std::sin(u), cT = std::cos(u), sO = std::sin(raan), cO = std::cos(raan);
    const double si = std::sin(i), ci = std::cos(i);
    Eigen::Matrix3d eq20;
    eq20 << -sT * cO - cT * ci * sO, -sT * sO + cT * ci * cO, cT * si,  //
        -si * sO, si * cO, -ci,                                        //
        -cT * cO + sT * ci * sO, -cT * sO - sT * ci * cO, -sT * si;
    ASSERT_LT((R - eq20).norm(), kTolRotation);
    ASSERT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), kTolRotation);
    ASSERT_NEAR(R.determinant(), 1.0, kTolRotation);
    // x_O is along the velocity of the circular orbit.
    ASSERT_LT((R.row(0).transpose() - s.v_I_m_s.normalized()).norm(), kTolRotation);
  }
}

TEST(dynamics_orbit, OrbitalFrameRateIsMinusNAboutY) {
  // Ṙ_OI = −[w_OI_O ×] R_OI; central difference over ±1 s (truncation n³h²/6 ≈ 2e-10).
  const CircularOrbit orbit({500e3, 1.7, 0.2, 0.9, false});
  constexpr double kStep_s = 1.0;
  const auto R_at = [&](double t) {
    const CircularOrbit::State s = orbit.At(t);
    return R_OI(s.r_I_m, s.v_I_m_s);
  };
  const Eigen::Matrix3d R_dot = (R_at(100.0 + kStep_s) - R_at(100.0 - kStep_s)) / (2.0 * kStep_s);
  const Eigen::Matrix3d expected = -Skew(w_OI_O(orbit.mean_motion_rad_s())) * R_at(100.0);
  EXPECT_LT((R_dot - expected).norm(), 1e-9);
  EXPECT_EQ(w_OI_O(1e-3), Eigen::Vector3d(0.0, -1e-3, 0.0));
}

TEST(dynamics_orbit, J2NodalDriftSignAndMagnitude) {
  // ISS-like orbit (400 km, 51.6°): widely published nodal regression ≈ −5.0 °/day.
  const CircularOrbit iss({400e3, 51.6 * kDegToRad, 0.0, 0.0, true});
  EXPECT_NEAR(iss.raan_rate_rad_s() * kDay_s * kRadToDeg, -5.0, 0.1);
  // Closed form with the library's radius (relative agreement = round-off).
  const double ratio = kWgs84SemiMajorAxis_m / iss.radius_m();
  const double expected = -1.5 * iss.mean_motion_rad_s() * kEarthJ2 * ratio * ratio * std::cos(51.6 * kDegToRad);
  EXPECT_NEAR(iss.raan_rate_rad_s(), expected, 1e-15 * std::fabs(expected));
  // Prograde drifts west, retrograde east, polar not at all; disabled → 0.
  EXPECT_LT(iss.raan_rate_rad_s(), 0.0);
  EXPECT_GT(CircularOrbit({500e3, 100.0 * kDegToRad, 0.0, 0.0, true}).raan_rate_rad_s(), 0.0);
  EXPECT_NEAR(CircularOrbit({500e3, kPi / 2.0, 0.0, 0.0, true}).raan_rate_rad_s(), 0.0, 1e-22);
  EXPECT_EQ(CircularOrbit({400e3, 51.6 * kDegToRad, 0.0, 0.0, false}).raan_rate_rad_s(), 0.0);
  // The propagated node moves at that rate.
  EXPECT_NEAR(iss.At(kDay_s).raan_rad, iss.raan_rate_rad_s() * kDay_s, 1e-15);
}

}  // namespace
}  // namespace magsim
