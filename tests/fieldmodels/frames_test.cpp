// Earth frames (docs/conventions.md "Frames"): WGS-84 geodetic ↔ ECEF, geocentric ↔ ECEF, R_NE
// (NED), R_IE (ECEF → inertial by GMST), paper Eq. 18 (spherical → geodetic NED) and the magnetic
// elements. Independent method: GeographicLib::Geocentric (C. Karney), exact to a few nm.
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <GeographicLib/Geocentric.hpp>
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "fieldmodels/frames.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "fieldmodels/spherical_harmonic.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

constexpr double kA = kWgs84SemiMajorAxis_m;
constexpr double kB = kWgs84SemiMajorAxis_m * (1.0 - kWgs84Flattening);  // polar semi-axis
constexpr int kTrials = 20000;

// Spacing of doubles at |x| (one unit in the last place).
double Ulp(double x) { return std::nextafter(std::fabs(x), INFINITY) - std::fabs(x); }

// Round trip of the height: 1e-9 m is the brief's bound, but ECEF coordinates of |r| ≤ 8.4e6 m are
// only resolved to ulp(8.4e6) = 1.9e-9 m, so GeodeticToEcef's own rounding (a few ulps of |r|) sets
// the floor. The bound used is 4 ulp(|r|) (≤ 7.5e-9 m): any real inversion error (the iteration's
// convergence, the height formula's branch) is orders of magnitude larger.
double HeightTolerance_m(const Eigen::Vector3d& r) { return 4.0 * Ulp(r.norm()); }
// Latitude: 1e-14 rad (6e-8 m on the ground), the brief's bound; rounding contributes ~1e-16 rad.
constexpr double kTolLatitude_rad = 1e-14;
constexpr double kTolLongitude_rad = 1e-14;
// Versus GeographicLib: its Reverse is accurate to ~5 nm for any point (GeographicLib
// Geocentric.hpp documentation); our own rounding adds a few ulps of |r| (≤ 2e-9 m each), so
// positions and heights must agree to 1e-8 m, latitudes to kTolLatitude_rad.
constexpr double kTolVsGeographicLib_m = 1e-8;

double WrapPi(double a) { return std::remainder(a, 2.0 * kPi); }

GeodeticPosition DrawGeodetic(std::mt19937& rng) {
  std::uniform_real_distribution<double> lat(-kPi / 2, kPi / 2), lon(-kPi, kPi), h(-1e3, 2000e3);
  return {lat(rng), lon(rng), h(rng)};
}

TEST(FieldFrames, GeodeticEcefRoundTrip) {
  // Truth: invariant (EcefToGeodetic is the inverse of GeodeticToEcef), random latitudes incl. near
  // the poles, heights −1 … 2000 km.
  std::mt19937 rng(1u);
  double worst_h = 0, worst_lat = 0;
  for (int i = 0; i < kTrials; ++i) {
    GeodeticPosition p = DrawGeodetic(rng);
    if (i < 20) p.latitude_rad = (i % 2 ? 1 : -1) * (kPi / 2 - 1e-9 * i);  // some points right at the poles
    const Eigen::Vector3d r = GeodeticToEcef(p);
    const GeodeticPosition q = EcefToGeodetic(r);
    worst_h = std::max(worst_h, std::fabs(q.height_m - p.height_m));
    worst_lat = std::max(worst_lat, std::fabs(q.latitude_rad - p.latitude_rad));
    ASSERT_NEAR(q.latitude_rad, p.latitude_rad, kTolLatitude_rad) << "h=" << p.height_m;
    ASSERT_NEAR(q.height_m, p.height_m, HeightTolerance_m(r)) << "lat=" << p.latitude_rad;
    if (std::fabs(std::cos(p.latitude_rad)) > 1e-6) {  // longitude is undefined on the axis
      ASSERT_NEAR(WrapPi(q.longitude_rad - p.longitude_rad), 0.0, kTolLongitude_rad);
    }
  }
  std::printf("round trip: worst |dh| = %.3g m, |dlat| = %.3g rad\n", worst_h, worst_lat);
}

TEST(FieldFrames, HandCases) {
  // Truth: closed form. Equator, lon 0, h 0 → (a, 0, 0); lon 90° → (0, a, 0); north pole → (0, 0, b)
  // with b = a(1 − f); south pole h = 1000 m → (0, 0, −(b + 1000)). Tolerance: 2 ulp of a (1.9e-9 m).
  const double tol = 2.0 * Ulp(kA);
  Eigen::Vector3d r = GeodeticToEcef({0.0, 0.0, 0.0});
  EXPECT_NEAR(r.x(), kA, tol);
  EXPECT_NEAR(r.y(), 0.0, tol);
  EXPECT_NEAR(r.z(), 0.0, tol);
  r = GeodeticToEcef({0.0, kPi / 2, 0.0});
  EXPECT_NEAR(r.x(), 0.0, tol);
  EXPECT_NEAR(r.y(), kA, tol);
  r = GeodeticToEcef({kPi / 2, 0.3, 0.0});
  EXPECT_NEAR(r.x(), 0.0, tol);
  EXPECT_NEAR(r.y(), 0.0, tol);
  EXPECT_NEAR(r.z(), kB, tol);
  r = GeodeticToEcef({-kPi / 2, 0.0, 1000.0});
  EXPECT_NEAR(r.z(), -(kB + 1000.0), tol);

  // And back: exact points on the axis and the equator.
  GeodeticPosition p = EcefToGeodetic({kA, 0.0, 0.0});
  EXPECT_NEAR(p.latitude_rad, 0.0, kTolLatitude_rad);
  EXPECT_NEAR(p.longitude_rad, 0.0, kTolLongitude_rad);
  EXPECT_NEAR(p.height_m, 0.0, tol);
  p = EcefToGeodetic({0.0, 0.0, kB + 500e3});
  EXPECT_DOUBLE_EQ(p.latitude_rad, kPi / 2);
  EXPECT_NEAR(p.height_m, 500e3, tol);
  p = EcefToGeodetic({0.0, 0.0, -kB});
  EXPECT_DOUBLE_EQ(p.latitude_rad, -kPi / 2);
  EXPECT_NEAR(p.height_m, 0.0, tol);
  // 45° geodetic, h = 0: ρ = z / (1 − e²) (normal meets the axis below the centre), both from N.
  const double e2 = kWgs84Flattening * (2.0 - kWgs84Flattening);
  const double N45 = kA / std::sqrt(1.0 - e2 * 0.5);
  r = GeodeticToEcef({kPi / 4, 0.0, 0.0});
  EXPECT_NEAR(r.x(), N45 * std::sqrt(0.5), tol);
  EXPECT_NEAR(r.z(), N45 * (1.0 - e2) * std::sqrt(0.5), tol);
}

TEST(FieldFrames, AgreesWithGeographicLib) {
  // Truth: independent method, GeographicLib::Geocentric::WGS84() (forward and reverse).
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  ASSERT_DOUBLE_EQ(earth.EquatorialRadius(), kA);
  ASSERT_DOUBLE_EQ(earth.Flattening(), kWgs84Flattening);
  std::mt19937 rng(2u);
  double worst_fwd = 0, worst_h = 0, worst_lat = 0;
  for (int i = 0; i < kTrials; ++i) {
    const GeodeticPosition p = DrawGeodetic(rng);
    double X, Y, Z;
    earth.Forward(p.latitude_rad * kRadToDeg, p.longitude_rad * kRadToDeg, p.height_m, X, Y, Z);
    const Eigen::Vector3d mine = GeodeticToEcef(p);
    worst_fwd = std::max(worst_fwd, (mine - Eigen::Vector3d(X, Y, Z)).norm());
    ASSERT_LE((mine - Eigen::Vector3d(X, Y, Z)).norm(), kTolVsGeographicLib_m);

    double lat_deg, lon_deg, h;
    earth.Reverse(mine.x(), mine.y(), mine.z(), lat_deg, lon_deg, h);
    const GeodeticPosition q = EcefToGeodetic(mine);
    worst_h = std::max(worst_h, std::fabs(q.height_m - h));
    worst_lat = std::max(worst_lat, std::fabs(q.latitude_rad - lat_deg * kDegToRad));
    ASSERT_NEAR(q.height_m, h, kTolVsGeographicLib_m);
    ASSERT_NEAR(q.latitude_rad, lat_deg * kDegToRad, kTolLatitude_rad);
    ASSERT_NEAR(WrapPi(q.longitude_rad - lon_deg * kDegToRad), 0.0, kTolLongitude_rad);
  }
  std::printf("vs GeographicLib: forward %.3g m, reverse height %.3g m, latitude %.3g rad\n", worst_fwd, worst_h,
              worst_lat);
}

TEST(FieldFrames, GeocentricEcefRoundTripAndDefinition) {
  // Truth: closed form (r = R(cos δ cos λ, cos δ sin λ, sin δ)) and invariant (round trip).
  // Angles come back through atan2 to a few ulps of π (4e-15 rad); radii to 4 ulp.
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> lat(-kPi / 2, kPi / 2), lon(-kPi, kPi), rad(6000e3, 9000e3);
  for (int i = 0; i < 2000; ++i) {
    const GeocentricPosition p{lat(rng), lon(rng), rad(rng)};
    const Eigen::Vector3d r = GeocentricToEcef(p);
    EXPECT_NEAR(r.norm(), p.radius_m, 4.0 * Ulp(p.radius_m));
    // Definition: z/|r| = sin δ, ρ/|r| = cos δ, atan2(y, x) = λ (each to a few ulps).
    EXPECT_NEAR(r.z() / r.norm(), std::sin(p.latitude_rad), 4e-16);
    EXPECT_NEAR(std::hypot(r.x(), r.y()) / r.norm(), std::cos(p.latitude_rad), 4e-16);
    const GeocentricPosition q = EcefToGeocentric(r);
    EXPECT_NEAR(q.latitude_rad, p.latitude_rad, 4e-15);
    EXPECT_NEAR(WrapPi(q.longitude_rad - p.longitude_rad), 0.0, 1e-14);
    EXPECT_NEAR(q.radius_m, p.radius_m, 4.0 * Ulp(p.radius_m));
  }
}

TEST(FieldFrames, RneIsARotationAndPointsNorthEastDown) {
  // Truth: definition of NED. Rows of R_NE are the north, east and down unit vectors in ECEF; at
  // (lat 0, lon 0) north = +z, east = +y, down = −x; at the north pole down = −z; orthonormal with
  // det +1 everywhere; the down axis is −(ellipsoid normal), i.e. −dr/dh of GeodeticToEcef.
  Eigen::Matrix3d R = R_NE(0.0, 0.0);
  EXPECT_LE((R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);   // z → north
  EXPECT_LE((R * Eigen::Vector3d::UnitY() - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);   // y → east
  EXPECT_LE((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);  // x → up (−down)
  R = R_NE(kPi / 2, 0.0);
  EXPECT_LE((R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  EXPECT_LE((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-15);  // north = −x at lon 0

  std::mt19937 rng(4u);
  for (int i = 0; i < 1000; ++i) {
    const GeodeticPosition p = DrawGeodetic(rng);
    R = R_NE(p.latitude_rad, p.longitude_rad);
    EXPECT_LE((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    // Down = −normal: moving up in height moves along −down.
    const Eigen::Vector3d up = GeodeticToEcef({p.latitude_rad, p.longitude_rad, p.height_m + 1.0}) -
                               GeodeticToEcef(p);
    EXPECT_LE((R * up - Eigen::Vector3d(0, 0, -1)).norm(), 1e-8);  // 1 m difference of ~7e6 m numbers
  }
}

// Bit-for-bit equality of doubles (EXPECT_EQ would let +0 and −0 pass).
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(FieldFrames, BlockConversionsGiveTheOnePointBits) {
  // Truth: the one-point functions (GeodeticToEcef, GeocentricToEcef, R_NE(…) · B_E), which `magsim
  // field` used per point before the block versions existed: the block versions must give the same
  // bits, including the sign of zero, for angles at the poles, the equator and the antimeridian,
  // zero field components and random points.
  std::mt19937 rng(21u);
  std::uniform_real_distribution<double> lat(-kPi / 2, kPi / 2), lon(-4 * kPi, 4 * kPi), h(-1e6, 4e7), b(-6e-5, 6e-5);
  std::vector<double> lat_rad{kPi / 2, -kPi / 2, 0.0, -0.0, kPi / 4}, lon_rad{0.0, -0.0, kPi, -kPi, 2 * kPi};
  std::vector<double> height{0.0, -0.0, 1e3, -1e3, 4e7}, Bx{0.0, -0.0, 0.0, 1e-5, -0.0}, By{0.0, 0.0, -0.0, 0.0, -0.0},
      Bz{0.0, -0.0, 1e-5, -0.0, -1e-5};
  while (lat_rad.size() < 20000) {
    lat_rad.push_back(lat(rng));
    lon_rad.push_back(lon(rng));
    height.push_back(h(rng));
    Bx.push_back(b(rng));
    By.push_back(b(rng));
    Bz.push_back(b(rng));
  }
  const std::size_t n = lat_rad.size();
  std::vector<double> sl(n), cl(n), so(n), co(n), x(n), y(n), z(n), xc(n), yc(n), zc(n);
  for (std::size_t i = 0; i < n; ++i) {
    const SinCos a = SinCos::Of(lat_rad[i]), o = SinCos::Of(lon_rad[i]);
    sl[i] = a.sin, cl[i] = a.cos, so[i] = o.sin, co[i] = o.cos;
  }
  const LatLonSinCos angles{sl.data(), cl.data(), so.data(), co.data()};
  GeodeticToEcef(n, angles, height.data(), x.data(), y.data(), z.data());
  GeocentricToEcef(n, angles, height.data(), xc.data(), yc.data(), zc.data());
  std::vector<Eigen::Vector3d> B_N(n);
  NedFromEcef(n, angles, Bx.data(), By.data(), Bz.data(), B_N.data());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const SinCos a{sl[i], cl[i]}, o{so[i], co[i]};
    const Eigen::Vector3d r = GeodeticToEcef(a, o, height[i]), rc = GeocentricToEcef(a, o, height[i]);
    const Eigen::Vector3d B = R_NE(a, o) * Eigen::Vector3d(Bx[i], By[i], Bz[i]);
    for (int j = 0; j < 3; ++j) {
      const double block[] = {x[i], y[i], z[i]}, block_c[] = {xc[i], yc[i], zc[i]};
      differing += !SameBits(block[j], r[j]) + !SameBits(block_c[j], rc[j]) + !SameBits(B_N[i][j], B[j]);
    }
  }
  EXPECT_EQ(differing, 0u);
}

TEST(FieldFrames, GeodeticNedFromSphericalIsRneOfEcefField) {
  // Truth: independent method. Paper Eq. 18 (spherical → geodetic NED, ε = geodetic − geocentric
  // latitude) must equal rotating the ECEF field with R_NE at the geodetic latitude; with ε = 0 (the
  // geocentric latitude) it must equal GeocentricNedFromSpherical and R_NE(geocentric latitude).
  // Both are exact rotations of the same vector: agreement to 1e-13 |B| (a few ulps per product).
  const SphericalHarmonicField field(LoadModel(magsim_test::DataFile("igrf/IGRF14.SHC"))->At(2025.0), 13);
  std::mt19937 rng(5u);
  for (int i = 0; i < 2000; ++i) {
    const GeodeticPosition p = DrawGeodetic(rng);
    const Eigen::Vector3d r = GeodeticToEcef(p);
    const GeocentricPosition c = EcefToGeocentric(r);
    const Eigen::Vector3d B_E = field.FieldEcef(r);
    const SphericalField B_S = field.FieldSpherical(r);
    const double tol = 1e-13 * B_E.norm();
    const Eigen::Vector3d via_rne = R_NE(p.latitude_rad, p.longitude_rad) * B_E;
    EXPECT_LE((GeodeticNedFromSpherical(B_S, p.latitude_rad, c.latitude_rad) - via_rne).norm(), tol);
    const Eigen::Vector3d geocentric = R_NE(c.latitude_rad, c.longitude_rad) * B_E;
    EXPECT_LE((GeocentricNedFromSpherical(B_S) - geocentric).norm(), tol);
    EXPECT_LE((GeodeticNedFromSpherical(B_S, c.latitude_rad, c.latitude_rad) - geocentric).norm(), tol);
  }
  // Sign of ε pinned by hand: at 45° N the geodetic latitude exceeds the geocentric one (ε > 0), so the
  // geodetic north axis tilts downward relative to the geocentric one: a purely radial (up) field
  // has B_N = −B_r sin ε < 0 and B_D = −B_r cos ε.
  SphericalField up;
  up.B_r_T = 1.0;
  const Eigen::Vector3d ned = GeodeticNedFromSpherical(up, 0.7854, 0.7820);
  EXPECT_LT(ned.x(), 0.0);
  EXPECT_NEAR(ned.z(), -std::cos(0.7854 - 0.7820), 1e-15);
}

TEST(FieldFrames, RieRoundTripAndDirection) {
  // Truth: definition (docs/conventions.md: v_I = R_IE v_E, E rotated from I by GMST about z).
  // gmst = 90°: the ECEF x axis (Greenwich meridian) points along inertial y.
  const Eigen::Matrix3d R = R_IE(kPi / 2);
  EXPECT_LE((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LE((R * Eigen::Vector3d::UnitY() + Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LE((R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // Earth rotates eastward: a point fixed on Earth advances counter-clockwise about +z in I.
  const Eigen::Vector3d p_E(1.0, 0.0, 0.0);
  const Eigen::Vector3d a = R_IE(0.3) * p_E, b = R_IE(0.3 + 1e-3) * p_E;
  EXPECT_GT(a.cross(b).z(), 0.0);

  // Products of 3×3 rotations: a few ulps (1.1e-16 each) per entry, hence 1e-15 / 4e-15.
  std::mt19937 rng(6u);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi), comp(-1e7, 1e7);
  for (int i = 0; i < 1000; ++i) {
    const double g = angle(rng);
    const Eigen::Matrix3d Rg = R_IE(g);
    EXPECT_LE((Rg * Rg.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
    EXPECT_LE((Rg.transpose() - R_IE(-g)).norm(), 1e-15);
    const Eigen::Vector3d v_E(comp(rng), comp(rng), comp(rng));
    EXPECT_LE((Rg.transpose() * (Rg * v_E) - v_E).norm(), 4e-15 * v_E.norm());
    EXPECT_LE((R_IE(g) * R_IE(0.5) - R_IE(g + 0.5)).norm(), 4e-15);  // rotations about z compose
  }
}

TEST(FieldFrames, MagneticElements) {
  // Truth: definitions (H = √(N² + E²), F = |B|, I = atan2(D, H) positive down, D = atan2(E, N)
  // positive east), with hand values.
  const MagneticElements e = ElementsFromNed({3.0, 4.0, 12.0});
  EXPECT_DOUBLE_EQ(e.horizontal_T, 5.0);
  EXPECT_DOUBLE_EQ(e.total_T, 13.0);
  EXPECT_NEAR(e.inclination_rad, std::atan(12.0 / 5.0), 1e-15);
  EXPECT_NEAR(e.declination_rad, std::atan(4.0 / 3.0), 1e-15);
  const MagneticElements w = ElementsFromNed({-1.0, -1.0, -1.0});  // pointing up and south-west
  EXPECT_NEAR(w.declination_rad, -3.0 * kPi / 4.0, 1e-15);
  EXPECT_LT(w.inclination_rad, 0.0);
}

}  // namespace
}  // namespace magsim
