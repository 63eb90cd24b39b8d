// Truth sources:
//  * Vallado, "Fundamentals of Astrodynamics and Applications", 4th ed. (2013), Example 5-1, p. 280:
//    on 2006 April 2, 00:00 UTC (JD_UT1 ≈ JD_UTC = 2 453 827.5) Algorithm 29 gives
//    r_Sun = 0.977 194 5 î + 0.192 442 4 ĵ + 0.083 430 8 k̂ au (mean equator and equinox of date);
//  * erfa (python3-erfa 2.0.0.1, ERFA 2.0.0 = SOFA 2021-05-12), an independent implementation of the
//    IAU models: the apparent geocentric Sun from the VSOP87-based epv00, rotated into magsim's I with
//    the IAU 1976/1980 precession-nutation matrix and the equation of the equinoxes, at 401 epochs
//    from 1950 to 2050 (tests/data/sun_erfa_reference.csv, written by tests/data/make_sun_reference.py;
//    provenance in its header and in tests/data/README.md).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/time.hpp"
#include "environment/sun.hpp"
#include "tests/environment/data_table.hpp"

namespace magsim {
namespace {

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

TEST(environment_sun, ReproducesValladoExample5_1) {
  const SunPosition sun = LowPrecisionSunPosition(UtcFromCalendar(2006, 4, 2));
  const Eigen::Vector3d r_au = sun.r_Sun_I_m / kAstronomicalUnit_m;
  const Eigen::Vector3d printed_au(0.9771945, 0.1924424, 0.0834308);
  // The book prints 7 decimals (±5e-8 au). Measured: x within 1.4e-7, y 1.1e-6, z 4.2e-7 au, i.e. a
  // 7e-5° smaller ecliptic longitude in the book (its intermediate rounding); 2e-6 au per component
  // is ~1e-4°, 100 times below the algorithm's 0.01°, and still catches any wrong coefficient (the
  // smallest, 0.0001396 cos 2M, weighs 1.4e-4 au).
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r_au[k], printed_au[k], 2e-6) << "component " << k;
  EXPECT_NEAR(sun.distance_au, printed_au.norm(), 2e-6);
  EXPECT_NEAR(sun.distance_au, r_au.norm(), 1e-15);
  std::printf("Vallado Example 5-1: r = (%.7f, %.7f, %.7f) au, %.2e deg from the printed vector\n", r_au.x(),
              r_au.y(), r_au.z(), AngleDeg(r_au, printed_au));
}

TEST(environment_sun, MatchesErfaWithinHundredthDegreeOver1950To2050) {
  const magsim_test::DataTable table = magsim_test::ReadDataTable("sun_erfa_reference.csv", 9, {0});
  ASSERT_EQ(table.rows.size(), 401u);
  double max_angle_deg = 0.0, sum_sq_deg2 = 0.0, max_distance_au = 0.0, max_frame_gap_deg = 0.0;
  for (const std::vector<double>& row : table.rows) {
    const SunPosition sun = LowPrecisionSunPosition(UtcTime{row[1]});
    const Eigen::Vector3d s_I(row[2], row[3], row[4]);
    const Eigen::Vector3d s_MOD(row[5], row[6], row[7]);
    const double angle_deg = AngleDeg(sun.r_Sun_I_m, s_I);
    max_angle_deg = std::max(max_angle_deg, angle_deg);
    sum_sq_deg2 += angle_deg * angle_deg;
    max_distance_au = std::max(max_distance_au, std::fabs(sun.distance_au - row[8]));
    max_frame_gap_deg = std::max(max_frame_gap_deg, AngleDeg(s_I, s_MOD));
  }
  const double rms_deg = std::sqrt(sum_sq_deg2 / static_cast<double>(table.rows.size()));
  std::printf("Sun vs erfa (I), 401 epochs 1950-2050: max %.5f deg, RMS %.5f deg; distance max %.2e au; "
              "I vs MOD up to %.5f deg\n",
              max_angle_deg, rms_deg, max_distance_au, max_frame_gap_deg);
  // The Astronomical Almanac states 0.01° for 1950–2050.
  EXPECT_LT(max_angle_deg, 0.01);
  // The distance series' truncation (terms below 1e-4 au dropped); the measured maximum is 8.4e-5 au.
  EXPECT_LT(max_distance_au, 1e-4);
  // The header's claim that I and MOD differ by the nutation of the pole only (≤ ~0.0032°),
  // below the algorithm's error, so that the MOD vector may be used in I unrotated.
  EXPECT_LT(max_frame_gap_deg, 0.0035);
}

TEST(environment_sun, DistanceSpansTheEarthsOrbitalPerihelionToAphelion) {
  // Closed form of a Keplerian orbit: r ∈ [a (1 − e), a (1 + e)], with the Earth's mean elements at
  // J2000 (Meeus, "Astronomical Algorithms", 2nd ed., Table 31.A: a = 1.000 001 018 au,
  // e = 0.016 708 62 − 0.000 042 037 T). Sampled hourly over 2024 (T = 0.24).
  const double a_au = 1.000001018, e = 0.01670862 - 0.000042037 * 0.24;
  double min_au = 2.0, max_au = 0.0;
  const UtcTime start = UtcFromCalendar(2024, 1, 1);
  for (int hour = 0; hour < 366 * 24; ++hour) {
    const double r_au = LowPrecisionSunPosition(start.PlusSeconds(3600.0 * hour)).distance_au;
    min_au = std::min(min_au, r_au);
    max_au = std::max(max_au, r_au);
  }
  // The series' coefficients are fixed at their J2000 values, so it misses e's decrease by 1.0e-5
  // by 2024 (measured: 1.0e-5 au at both ends); 5e-5 au leaves room for the hourly sampling.
  EXPECT_NEAR(min_au, a_au * (1.0 - e), 5e-5);
  EXPECT_NEAR(max_au, a_au * (1.0 + e), 5e-5);
  std::printf("2024 distance: min %.7f au (a(1-e) = %.7f), max %.7f au (a(1+e) = %.7f)\n", min_au, a_au * (1.0 - e),
              max_au, a_au * (1.0 + e));
}

}  // namespace
}  // namespace magsim
