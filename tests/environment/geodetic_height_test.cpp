// Truth sources: GeographicLib's Geocentric::WGS84().Reverse (C. F. F. Karney, an independent exact
// ECEF → geodetic conversion, used here as the comparator only); the closed forms at the equator
// (h = p − a) and at the poles (h = |z| − b); the invariance under rotations about z (I vs E).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Core>
#include <GeographicLib/Geocentric.hpp>
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/elementary_rotations.hpp"
#include "environment/geodetic_height.hpp"

namespace magsim {
namespace {

const double kPolarRadius_m = kWgs84SemiMajorAxis_m * (1.0 - kWgs84Flattening);

TEST(environment_geodetic_height, MatchesGeographicLibToAMicrometreFromGroundTo40000Km) {
  const GeographicLib::Geocentric& wgs84 = GeographicLib::Geocentric::WGS84();
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double max_error_m = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    // Heights spread over 0–40 000 km (denser low down), latitudes uniform in sin (all of them,
    // poles included in the tail), longitudes uniform.
    const double height_m = 4.0e7 * std::pow(unit(rng), 3.0);
    const double latitude_deg = std::asin(2.0 * unit(rng) - 1.0) * kRadToDeg;
    const double longitude_deg = 360.0 * unit(rng) - 180.0;
    double x, y, z;
    wgs84.Forward(latitude_deg, longitude_deg, height_m, x, y, z);
    const double h_m = GeodeticHeight_m(Eigen::Vector3d(x, y, z));
    max_error_m = std::max(max_error_m, std::fabs(h_m - height_m));
    ASSERT_LT(std::fabs(h_m - height_m), 1e-6) << "lat " << latitude_deg << " h " << height_m;
  }
  std::printf("GeodeticHeight_m vs GeographicLib, 20000 points 0-40000 km: max |dh| = %.2e m\n", max_error_m);
}

TEST(environment_geodetic_height, ClosedFormsAtTheEquatorAndThePoles) {
  for (double h_m : {0.0, 200e3, 500e3, 1000e3, 36000e3}) {
    EXPECT_NEAR(GeodeticHeight_m(Eigen::Vector3d(kWgs84SemiMajorAxis_m + h_m, 0.0, 0.0)), h_m, 1e-6);
    EXPECT_NEAR(GeodeticHeight_m(Eigen::Vector3d(0.0, -(kWgs84SemiMajorAxis_m + h_m), 0.0)), h_m, 1e-6);
    EXPECT_NEAR(GeodeticHeight_m(Eigen::Vector3d(0.0, 0.0, kPolarRadius_m + h_m)), h_m, 1e-6);
    EXPECT_NEAR(GeodeticHeight_m(Eigen::Vector3d(0.0, 0.0, -(kPolarRadius_m + h_m))), h_m, 1e-6);
  }
}

TEST(environment_geodetic_height, SameInIAndEAnyRotationAboutZ) {
  const Eigen::Vector3d r_E_m(4.1e6, -2.3e6, 4.9e6);
  const double h_m = GeodeticHeight_m(r_E_m);
  for (double gmst_rad : {0.3, 1.7, 4.0}) {
    EXPECT_NEAR(GeodeticHeight_m(R3(-gmst_rad) * r_E_m), h_m, 1e-7);
  }
}

}  // namespace
}  // namespace magsim
