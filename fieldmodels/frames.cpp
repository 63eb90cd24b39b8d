#include "frames.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace magsim {
namespace {

constexpr double kA = kWgs84SemiMajorAxis_m;
constexpr double kE2 = kWgs84Flattening * (2.0 - kWgs84Flattening);  // first eccentricity squared

}  // namespace

Eigen::Vector3d GeodeticToEcef(const GeodeticPosition& p) {
  return GeodeticToEcef(SinCos::Of(p.latitude_rad), SinCos::Of(p.longitude_rad), p.height_m);
}

Eigen::Vector3d GeodeticToEcef(SinCos latitude, SinCos longitude, double height_m) {
  const double sl = latitude.sin, cl = latitude.cos;
  const double prime_vertical = kA / std::sqrt(1.0 - kE2 * sl * sl);
  const double rho = (prime_vertical + height_m) * cl;
  return {rho * longitude.cos, rho * longitude.sin, (prime_vertical * (1.0 - kE2) + height_m) * sl};
}

GeodeticPosition EcefToGeodetic(const Eigen::Vector3d& r) {
  const double rho = std::hypot(r.x(), r.y());
  const double lon = std::atan2(r.y(), r.x());
  if (rho == 0.0) {
    const double b = kA * (1.0 - kWgs84Flattening);
    return {std::copysign(kPi / 2.0, r.z()), lon, std::fabs(r.z()) - b};
  }
  // Fixed-point iteration on tan(latitude) in the form that converges for every height
  // (φ ← atan(z / (ρ (1 − e² N/(N + h))))); stops when the latitude no longer changes.
  double lat = std::atan2(r.z(), rho * (1.0 - kE2));
  double height = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double sl = std::sin(lat);
    const double prime_vertical = kA / std::sqrt(1.0 - kE2 * sl * sl);
    const double cl = std::cos(lat);
    // The height from whichever of ρ, z is better conditioned at this latitude.
    height = std::fabs(cl) > 0.5 ? rho / cl - prime_vertical : r.z() / sl - prime_vertical * (1.0 - kE2);
    const double next = std::atan2(r.z(), rho * (1.0 - kE2 * prime_vertical / (prime_vertical + height)));
    if (std::fabs(next - lat) < 1e-15) {
      lat = next;
      break;
    }
    lat = next;
  }
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double prime_vertical = kA / std::sqrt(1.0 - kE2 * sl * sl);
  height = std::fabs(cl) > 0.5 ? rho / cl - prime_vertical : r.z() / sl - prime_vertical * (1.0 - kE2);
  return {lat, lon, height};
}

Eigen::Vector3d GeocentricToEcef(const GeocentricPosition& p) {
  return GeocentricToEcef(SinCos::Of(p.latitude_rad), SinCos::Of(p.longitude_rad), p.radius_m);
}

Eigen::Vector3d GeocentricToEcef(SinCos latitude, SinCos longitude, double radius_m) {
  const double cl = latitude.cos;
  return {radius_m * cl * longitude.cos, radius_m * cl * longitude.sin, radius_m * latitude.sin};
}

GeocentricPosition EcefToGeocentric(const Eigen::Vector3d& r) {
  return {std::atan2(r.z(), std::hypot(r.x(), r.y())), std::atan2(r.y(), r.x()), r.norm()};
}

Eigen::Matrix3d R_NE(double lat, double lon) { return R_NE(SinCos::Of(lat), SinCos::Of(lon)); }

Eigen::Matrix3d R_NE(SinCos latitude, SinCos longitude) {
  const double sl = latitude.sin, cl = latitude.cos, so = longitude.sin, co = longitude.cos;
  Eigen::Matrix3d R;
  R << -sl * co, -sl * so, cl,  // north
      -so, co, 0.0,             // east
      -cl * co, -cl * so, -sl;  // down
  return R;
}

// The block versions call the one-point functions of this file, which the compiler inlines: one
// formula, and loops without calls that it can vectorise (only IEEE-exact operations: +, ×, ÷, √).
namespace {

// The outputs are declared not to alias the inputs (the callers' arrays are distinct), without which
// GCC does not vectorise a loop with this many arrays.
template <class OnePoint>
void ToEcefBlock(std::size_t count, const LatLonSinCos& a, const double* __restrict distance_m, double* __restrict x_m,
                 double* __restrict y_m, double* __restrict z_m, OnePoint one_point) {
  const double *sin_lat = a.sin_lat, *cos_lat = a.cos_lat, *sin_lon = a.sin_lon, *cos_lon = a.cos_lon;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d r = one_point(SinCos{sin_lat[i], cos_lat[i]}, SinCos{sin_lon[i], cos_lon[i]}, distance_m[i]);
    x_m[i] = r.x();
    y_m[i] = r.y();
    z_m[i] = r.z();
  }
}

}  // namespace

void GeodeticToEcef(std::size_t count, const LatLonSinCos& a, const double* height_m, double* x_m, double* y_m,
                    double* z_m) {
  ToEcefBlock(count, a, height_m, x_m, y_m, z_m,
              [](SinCos lat, SinCos lon, double h_m) { return GeodeticToEcef(lat, lon, h_m); });
}

void GeocentricToEcef(std::size_t count, const LatLonSinCos& a, const double* radius_m, double* x_m, double* y_m,
                      double* z_m) {
  ToEcefBlock(count, a, radius_m, x_m, y_m, z_m,
              [](SinCos lat, SinCos lon, double r_m) { return GeocentricToEcef(lat, lon, r_m); });
}

// R_NE(…) · B_E written out so that the loop vectorises across points (the per-point Eigen product
// builds a matrix and vectorises within one row pair only). The operations and their order are those
// of the fixed-size product: rows 0 and 1 summed left to right, row 2 as c0 + (c1 + c2), including
// the east row's 0·B_z (it decides the sign of a zero). frames_test compares the two bit for bit.
void NedFromEcef(std::size_t count, const LatLonSinCos& a, const double* B_x, const double* B_y, const double* B_z,
                 Eigen::Vector3d* B_N) {
  for (std::size_t i = 0; i < count; ++i) {
    const double sl = a.sin_lat[i], cl = a.cos_lat[i], so = a.sin_lon[i], co = a.cos_lon[i];
    const double x = B_x[i], y = B_y[i], z = B_z[i];
    const double north = ((-sl * co) * x + (-sl * so) * y) + cl * z;
    const double east = (-so * x + co * y) + 0.0 * z;
    const double down = (-cl * co) * x + ((-cl * so) * y + (-sl) * z);
    B_N[i] = Eigen::Vector3d(north, east, down);
  }
}

Eigen::Matrix3d R_IE(double gmst_rad) {
  const double c = std::cos(gmst_rad), s = std::sin(gmst_rad);
  Eigen::Matrix3d R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

Eigen::Vector3d GeocentricNedFromSpherical(const SphericalField& B) { return {-B.B_theta_T, B.B_phi_T, -B.B_r_T}; }

Eigen::Vector3d GeodeticNedFromSpherical(const SphericalField& B, double geodetic_latitude_rad,
                                         double geocentric_latitude_rad) {
  const double eps = geodetic_latitude_rad - geocentric_latitude_rad;
  const double ce = std::cos(eps), se = std::sin(eps);
  return {-B.B_theta_T * ce - B.B_r_T * se, B.B_phi_T, B.B_theta_T * se - B.B_r_T * ce};
}

MagneticElements ElementsFromNed(const Eigen::Vector3d& B) {
  MagneticElements e;
  e.horizontal_T = std::hypot(B.x(), B.y());
  e.total_T = B.norm();
  e.inclination_rad = std::atan2(B.z(), e.horizontal_T);
  e.declination_rad = std::atan2(B.y(), B.x());
  return e;
}

}  // namespace magsim
