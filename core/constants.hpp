#pragma once
/// Physical constants fixed by docs/conventions.md ("Constants"). SI units throughout.

namespace magsim {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

inline constexpr double kWgs84SemiMajorAxis_m = 6378137.0;          ///< WGS-84 a [m]
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;      ///< WGS-84 f [-]
inline constexpr double kGeomagneticReferenceRadius_m = 6371200.0;   ///< a_ref of IGRF/WMM [m]
inline constexpr double kEarthMu_m3_s2 = 3.986004418e14;             ///< μ⊕ [m³/s²]
inline constexpr double kEarthJ2 = 1.08262668e-3;                    ///< J2 [-]
/// Rotation rate of E relative to I: the rate of GMST (core/time.hpp, 1.00273790935 turns per mean
/// solar day), because I is E turned back by GMST. It is the WGS-84 value 7.292115e-5 rad/s to
/// 1.2e-7 relative. The atmosphere co-rotates at this rate (dynamics/disturbances/) [rad/s].
inline constexpr double kEarthRotationRate_rad_s = 1.00273790935 * 2.0 * kPi / 86400.0;
/// Circular orbit radius = kOrbitReferenceRadius_m + altitude (the papers' "500 km orbit").
inline constexpr double kOrbitReferenceRadius_m = kWgs84SemiMajorAxis_m;

inline constexpr double kAstronomicalUnit_m = 149597870700.0;  ///< au, IAU 2012 Resolution B2 (exact) [m]
inline constexpr double kSpeedOfLight_m_s = 299792458.0;        ///< c, exact by the SI definition [m/s]

inline constexpr double kNanoteslaPerTesla = 1e9;
inline constexpr double kTeslaPerNanotesla = 1e-9;

/// Largest spherical-harmonic degree the evaluator supports (stack arrays are sized by it).
/// IGRF-12/13/14 are degree 13 and WMM degree 12.
inline constexpr int kMaxDegree = 16;

}  // namespace magsim
