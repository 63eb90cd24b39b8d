#pragma once
/// The orbit of a scenario sampled at a fixed interval from the epoch to epoch + duration_s: what
/// `magsim orbit` writes as CSV and the Python module's `magsim.orbit` returns as arrays (one
/// function computes both). Per sample: position and velocity in I and in E
/// (v_E = R_EI (v_I − ω_E ẑ × r_I), ω_E the IAU-1982 GMST rate), WGS-84 geodetic latitude,
/// longitude and height; the Sun from the Earth's centre in I (low-precision ephemeris, the mean
/// equator and equinox of date used as I) and the satellite's illuminated fraction ν with the
/// scenario's shadow model (environment.shadow).
#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include "core/time.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/io/argument_style.hpp"

namespace magsim {

/// Numeric columns of a sample, after time_s and utc (the CSV header's names, units in the suffix).
inline constexpr std::size_t kOrbitValueCount = 19;
inline constexpr std::array<const char*, kOrbitValueCount> kOrbitColumns{
    "x_I_km",  "y_I_km",  "z_I_km",  "vx_I_km_s", "vy_I_km_s",     "vz_I_km_s",     "x_E_km",     "y_E_km",
    "z_E_km", "vx_E_km_s", "vy_E_km_s", "vz_E_km_s", "latitude_deg", "longitude_deg", "altitude_km",
    "sun_x_I_km", "sun_y_I_km", "sun_z_I_km", "illuminated_fraction"};

/// The sample interval [s]: `requested_s`, or when it is not given output.log_interval_s (step_s when
/// that is 0). Given means given: a requested 0 is outside the range, not the default. Throws
/// InputError naming the `interval_s` argument unless it is in (0, duration_s] and gives at most 1e7
/// samples.
double OrbitSampleInterval(const ScenarioConfig& config, std::optional<double> requested_s, const ArgumentStyle& style);

/// Calls `sample(t_s, utc, values)` for t = 0, interval_s, … ≤ duration_s, in order; `values` are
/// kOrbitColumns' [km, km/s, deg]. Throws InputError (naming the configuration) at the first sample
/// that is not finite, before passing it on.
void SampleOrbit(const ScenarioConfig& config, double interval_s,
                 const std::function<void(double t_s, UtcTime utc, std::span<const double, kOrbitValueCount> values)>& sample);

}  // namespace magsim
