#pragma once
/// Low-precision solar ephemeris: the Astronomical Almanac formulae as given in Vallado,
/// "Fundamentals of Astrodynamics and Applications" (4th ed., 2013), Algorithm 29 (SUN),
/// with T in Julian centuries from J2000.0:
///   λ_M = 280.460° + 36 000.771° T_UT1                               (mean longitude)
///   M   = 357.529 109 2° + 35 999.050 34° T_TDB                       (mean anomaly)
///   λ   = λ_M + 1.914 666 471° sin M + 0.019 994 643° sin 2M         (ecliptic longitude; latitude 0)
///   r   = 1.000 140 612 − 0.016 708 617 cos M − 0.000 139 589 cos 2M  [au]
///   ε   = 23.439 291° − 0.013 004 2° T_TDB                            (mean obliquity)
///   r_Sun = r (cos λ, cos ε sin λ, sin ε sin λ)
///
/// Frame of the output. λ_M includes the annual aberration (−20.5″) and no nutation, and ε is the
/// mean obliquity, so the vector is the apparent Sun in the MEAN equator and equinox of date (MOD),
/// Vallado's own label for it. magsim's I (E turned back by GMST, core/time.hpp) is neither MOD nor
/// the true-of-date frame TOD: its z axis is the true pole, and its x axis lies on the true equator
/// at the equation of the equinoxes (Δψ cos ε ≤ 1.1 s of time, ≤ 0.0044°) from the true equinox.
/// I and MOD therefore differ by the nutation of the pole only, ≤ √(Δε² + (Δψ sin ε)²) ≈ 0.0032°,
/// below the algorithm's own error; the vector is used as r_Sun_I unrotated. The test measures
/// the total against erfa (IAU 1976/1980 precession-nutation, the apparent Sun, rotated exactly into
/// I): at most 0.0083° (RMS 0.0034°) over 401 epochs from 1950 to 2050, and 8.4e-5 au in distance;
/// erfa's I and MOD directions differ by up to 0.0027° over the same epochs.
///
/// Time scales. The input is UTC (core/time.hpp); UT1 = UTC (|UT1 − UTC| < 0.9 s moves the Sun by
/// < 1e-5°) and T_TDB = T_UTC as Vallado allows: the neglected TT − UT (29 s in 1950, 69 s in
/// 2024, ≲ 100 s by 2050) shifts M by < 0.0012°, which moves λ by < 4e-5° and r by < 4e-7 au.
/// Validity: 1950–2050 (the Almanac's stated range); outside it the error grows slowly with time.
/// Never throws; finite for any finite input.
#include <Eigen/Core>

#include "core/time.hpp"

namespace magsim {

/// Nominal solar radius R☉, IAU 2015 Resolution B3 [m].
inline constexpr double kSunRadius_m = 6.957e8;

struct SunPosition {            // a signal: the Sun seen from the Earth's centre
  Eigen::Vector3d r_Sun_I_m;    ///< geocentric position of the Sun in I [m]
  double distance_au;           ///< |r_Sun_I| [au]
};

SunPosition LowPrecisionSunPosition(UtcTime t);

}  // namespace magsim
