#include "orbit_table.hpp"

#include <cmath>

#include <Eigen/Geometry>  // cross()

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "fieldmodels/frames.hpp"
#include "environment/shadow.hpp"
#include "environment/sun.hpp"
#include "orbits/orbit_propagator.hpp"
#include "sim/io/general_format.hpp"

namespace magsim {
namespace {

// A cap on samples, so that a tiny interval cannot produce an unbounded file or array.
constexpr double kMaxSamples = 1e7;

}  // namespace

double OrbitSampleInterval(const ScenarioConfig& c, std::optional<double> requested_s, const ArgumentStyle& style) {
  const double interval_s = requested_s ? *requested_s : c.log_interval_s > 0.0 ? c.log_interval_s : c.step_s;
  const std::string argument = style.Name("interval_s") + " = " + FormatDouble(interval_s);
  if (!(interval_s > 0.0) || !std::isfinite(interval_s) || interval_s > c.duration_s) {
    throw InputError(argument + ": must be in (0, duration_s = " + FormatDouble(c.duration_s) + "]");
  }
  if (c.duration_s / interval_s + 1.0 > kMaxSamples) {
    throw InputError(argument + ": more than 1e7 rows; choose a larger interval");
  }
  return interval_s;
}

void SampleOrbit(const ScenarioConfig& c, double interval_s,
                 const std::function<void(double, UtcTime, std::span<const double, kOrbitValueCount>)>& sample) {
  auto orbit = MakeOrbitPropagator(c.orbit, c.epoch);
  const double rows = std::floor(c.duration_s / interval_s + 1e-9) + 1.0;
  for (long long k = 0; k < static_cast<long long>(rows); ++k) {
    const double t = static_cast<double>(k) * interval_s;
    const OrbitState s = orbit->At(t);
    const Eigen::Matrix3d R_IE_t = R_IE(GreenwichMeanSiderealAngle(c.epoch.PlusSeconds(t)));
    const Eigen::Vector3d r_E = R_IE_t.transpose() * s.r_I_m;
    // ω_E: the IAU-1982 GMST rate (core/constants.hpp).
    const Eigen::Vector3d v_E =
        R_IE_t.transpose() * (s.v_I_m_s - Eigen::Vector3d(0.0, 0.0, kEarthRotationRate_rad_s).cross(s.r_I_m));
    const GeodeticPosition g = EcefToGeodetic(r_E);
    const SunPosition sun = LowPrecisionSunPosition(c.epoch.PlusSeconds(t));
    const double nu = IlluminatedFraction(c.environment.shadow, s.r_I_m, sun.r_Sun_I_m);
    const std::array<double, kOrbitValueCount> values{s.r_I_m.x() / 1e3,   s.r_I_m.y() / 1e3,   s.r_I_m.z() / 1e3,
                                        s.v_I_m_s.x() / 1e3, s.v_I_m_s.y() / 1e3, s.v_I_m_s.z() / 1e3,
                                        r_E.x() / 1e3,       r_E.y() / 1e3,       r_E.z() / 1e3,
                                        v_E.x() / 1e3,       v_E.y() / 1e3,       v_E.z() / 1e3,
                                        g.latitude_rad * kRadToDeg, g.longitude_rad * kRadToDeg, g.height_m / 1e3,
                                        sun.r_Sun_I_m.x() / 1e3,    sun.r_Sun_I_m.y() / 1e3,     sun.r_Sun_I_m.z() / 1e3,
                                        nu};
    for (double v : values) {
      if (!std::isfinite(v)) throw InputError(ClipForMessage(c.source_file) + ": orbit at t = " + FormatDouble(t) + " s is not finite");
    }
    sample(t, c.epoch.PlusSeconds(t), values);
  }
}

}  // namespace magsim
