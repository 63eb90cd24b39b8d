#include "environment/sun.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace magsim {
namespace {

constexpr double kSecondsPerJulianCentury = 86400.0 * 36525.0;

// An angle in degrees reduced to [0, 360) before it becomes an argument of sin/cos, so that the
// ~3.6e4° of a century from J2000 costs no precision in the trigonometry (floor, cheaper than fmod;
// the product's rounding, < 1e-11°, does not matter here).
double ReducedRad(double angle_deg) { return (angle_deg - 360.0 * std::floor(angle_deg / 360.0)) * kDegToRad; }

}  // namespace

SunPosition LowPrecisionSunPosition(UtcTime t) {
  // T_UT1 = T_TDB = T_UTC (header: the time-scale approximations and their size).
  const double T = t.seconds_since_j2000 / kSecondsPerJulianCentury;
  const double mean_longitude_deg = 280.460 + 36000.771 * T;
  const double M = ReducedRad(357.5291092 + 35999.05034 * T);
  const double sin_M = std::sin(M), cos_M = std::cos(M);
  const double sin_2M = 2.0 * sin_M * cos_M, cos_2M = cos_M * cos_M - sin_M * sin_M;
  const double ecliptic_longitude = ReducedRad(mean_longitude_deg + 1.914666471 * sin_M + 0.019994643 * sin_2M);
  const double distance_au = 1.000140612 - 0.016708617 * cos_M - 0.000139589 * cos_2M;
  const double obliquity = (23.439291 - 0.0130042 * T) * kDegToRad;
  const double sin_lambda = std::sin(ecliptic_longitude);
  const double r_m = distance_au * kAstronomicalUnit_m;
  return {Eigen::Vector3d(r_m * std::cos(ecliptic_longitude), r_m * std::cos(obliquity) * sin_lambda,
                          r_m * std::sin(obliquity) * sin_lambda),
          distance_au};
}

}  // namespace magsim
