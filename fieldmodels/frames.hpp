#pragma once
/// Earth frames of docs/conventions.md: WGS-84 geodetic ↔ ECEF (E), local spherical (S) and NED (N),
/// and ECEF ↔ inertial (I) by one rotation about z by GMST (paper Eq. 19; precession, nutation and
/// polar motion are neglected, as the papers do).
/// Rotation notation: R_AB maps B-coordinates to A-coordinates (v_A = R_AB · v_B).
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "spherical_harmonic.hpp"

namespace magsim {

struct GeodeticPosition {
  double latitude_rad{0.0};   ///< WGS-84 geodetic latitude [rad]
  double longitude_rad{0.0};  ///< east longitude [rad]
  double height_m{0.0};       ///< height above the ellipsoid [m]
};

struct GeocentricPosition {
  double latitude_rad{0.0};   ///< geocentric latitude = 90° − colatitude [rad]
  double longitude_rad{0.0};  ///< east longitude [rad]
  double radius_m{0.0};       ///< distance from the Earth's centre [m]
};

/// The sine and cosine of one angle, computed once where a position and a rotation both need them
/// (the overloads below give the same bits as the ones taking angles).
struct SinCos {
  double sin{0.0};  ///< [-]
  double cos{1.0};  ///< [-]
  static SinCos Of(double angle_rad) { return {std::sin(angle_rad), std::cos(angle_rad)}; }
};

Eigen::Vector3d GeodeticToEcef(const GeodeticPosition& p);
Eigen::Vector3d GeodeticToEcef(SinCos latitude, SinCos longitude, double height_m);
/// Exact inverse (iterated to machine precision; valid from the centre's neighbourhood to deep space).
GeodeticPosition EcefToGeodetic(const Eigen::Vector3d& r_E_m);

Eigen::Vector3d GeocentricToEcef(const GeocentricPosition& p);
Eigen::Vector3d GeocentricToEcef(SinCos latitude, SinCos longitude, double radius_m);
GeocentricPosition EcefToGeocentric(const Eigen::Vector3d& r_E_m);

/// R_NE: ECEF → NED whose down axis is −(normal) of the ellipsoid at geodetic latitude/longitude.
/// With the geocentric latitude it gives the geocentric NED frame (down = −r̂).
Eigen::Matrix3d R_NE(double latitude_rad, double longitude_rad);
Eigen::Matrix3d R_NE(SinCos latitude, SinCos longitude);

/// The latitudes and longitudes of a block of points as sines and cosines, one array each (structure of
/// arrays, so that the conversions below run as loops over the points that the compiler vectorises).
struct LatLonSinCos {
  const double* sin_lat;  ///< [-]
  const double* cos_lat;  ///< [-]
  const double* sin_lon;  ///< [-]
  const double* cos_lon;  ///< [-]
};

/// GeodeticToEcef / GeocentricToEcef(SinCos, SinCos, …) of `count` points at once: height above the
/// ellipsoid or radius [m] in, x, y, z [m] out. The same operations per point, so the same bits.
void GeodeticToEcef(std::size_t count, const LatLonSinCos& angles, const double* height_m, double* x_m, double* y_m,
                    double* z_m);
void GeocentricToEcef(std::size_t count, const LatLonSinCos& angles, const double* radius_m, double* x_m, double* y_m,
                      double* z_m);
/// B_N = R_NE(latitude, longitude) · B_E for `count` points (B_E given by components); the same bits
/// as R_NE(SinCos, SinCos) · B_E as Eigen evaluates it in the default build (frames_test checks it).
void NedFromEcef(std::size_t count, const LatLonSinCos& angles, const double* B_x, const double* B_y, const double* B_z,
                 Eigen::Vector3d* B_N);

/// R_IE: ECEF → inertial for Greenwich sidereal angle `gmst_rad` (v_I = R_IE · v_E).
Eigen::Matrix3d R_IE(double gmst_rad);

/// Spherical components → geocentric NED: N = −B_θ, E = B_φ, D = −B_r.
Eigen::Vector3d GeocentricNedFromSpherical(const SphericalField& B_S);

/// Spherical components → geodetic NED by paper Eq. 18 with ε = geodetic − geocentric latitude (exact ε).
Eigen::Vector3d GeodeticNedFromSpherical(const SphericalField& B_S, double geodetic_latitude_rad,
                                         double geocentric_latitude_rad);

/// The magnetic elements derived from NED components.
struct MagneticElements {
  double horizontal_T{0.0};       ///< H = √(N² + E²) [T]
  double total_T{0.0};            ///< F = |B| [T]
  double inclination_rad{0.0};    ///< I = atan2(D, H) [rad], positive down
  double declination_rad{0.0};    ///< D = atan2(E, N) [rad], positive east
};
MagneticElements ElementsFromNed(const Eigen::Vector3d& B_N_T);

}  // namespace magsim
