#include "orbit_command.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>  // cross()

#include "core/constants.hpp"
#include "fieldmodels/frames.hpp"
#include "core/input_error.hpp"
#include "core/time.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/csv.hpp"
#include "sim/io/general_format.hpp"
#include "environment/shadow.hpp"
#include "environment/sun.hpp"
#include "orbits/orbit_propagator.hpp"
#include "sim/config/scenario_config.hpp"

namespace magsim {
namespace {

// d(GMST)/dt of the IAU-1982 expression at J2000 [rad/s] (1.00273790935 turns per solar day).
constexpr double kEarthRotationRate_rad_s = 1.00273790935 * 2.0 * kPi / 86400.0;
// A cap on rows, so that a tiny --interval-s cannot produce an unbounded file.
constexpr double kMaxRows = 1e7;

constexpr const char* kHeader =
    "time_s,utc,x_I_km,y_I_km,z_I_km,vx_I_km_s,vy_I_km_s,vz_I_km_s,x_E_km,y_E_km,z_E_km,vx_E_km_s,vy_E_km_s,"
    "vz_E_km_s,latitude_deg,longitude_deg,altitude_km,sun_x_I_km,sun_y_I_km,sun_z_I_km,illuminated_fraction\n";

void WriteOrbitCsv(const ScenarioConfig& c, double interval_s, std::ostream& out) {
  auto orbit = MakeOrbitPropagator(c.orbit, c.epoch);
  out << kHeader;
  const double rows = std::floor(c.duration_s / interval_s + 1e-9) + 1.0;
  for (long long k = 0; k < static_cast<long long>(rows); ++k) {
    const double t = static_cast<double>(k) * interval_s;
    const OrbitState s = orbit->At(t);
    const Eigen::Matrix3d R_IE_t = R_IE(GreenwichMeanSiderealAngle(c.epoch.PlusSeconds(t)));
    const Eigen::Vector3d r_E = R_IE_t.transpose() * s.r_I_m;
    const Eigen::Vector3d v_E =
        R_IE_t.transpose() * (s.v_I_m_s - Eigen::Vector3d(0.0, 0.0, kEarthRotationRate_rad_s).cross(s.r_I_m));
    const GeodeticPosition g = EcefToGeodetic(r_E);
    // The Sun from the Earth's centre in I (environment/sun.hpp) and the satellite's illuminated
    // fraction with the scenario's shadow model (environment.shadow).
    const SunPosition sun = LowPrecisionSunPosition(c.epoch.PlusSeconds(t));
    const double nu = IlluminatedFraction(c.environment.shadow, s.r_I_m, sun.r_Sun_I_m);
    const double values[] = {s.r_I_m.x() / 1e3, s.r_I_m.y() / 1e3, s.r_I_m.z() / 1e3, s.v_I_m_s.x() / 1e3,
                             s.v_I_m_s.y() / 1e3, s.v_I_m_s.z() / 1e3, r_E.x() / 1e3, r_E.y() / 1e3, r_E.z() / 1e3,
                             v_E.x() / 1e3, v_E.y() / 1e3, v_E.z() / 1e3, g.latitude_rad * kRadToDeg,
                             g.longitude_rad * kRadToDeg, g.height_m / 1e3, sun.r_Sun_I_m.x() / 1e3,
                             sun.r_Sun_I_m.y() / 1e3, sun.r_Sun_I_m.z() / 1e3, nu};
    std::vector<CsvCell> row = {t, FormatUtcIso8601(c.epoch.PlusSeconds(t))};
    for (double v : values) {
      if (!std::isfinite(v)) throw InputError(ClipForMessage(c.source_file) + ": orbit at t = " + FormatDouble(t) + " s is not finite");
      row.emplace_back(v);
    }
    out << CsvLine(row);
  }
}

}  // namespace

void AddOrbitSubcommand(CLI::App& app) {
  struct Options {
    std::string config;
    std::vector<std::string> sets;
    double interval_s{0.0};
    std::string output;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("orbit", "Write the orbit of a scenario as CSV (inertial, Earth-fixed, geodetic)");
  cmd->add_option("config", o->config, "Scenario YAML file (its epoch, duration_s and orbit section)")->required();
  cmd->add_option("--set", o->sets, "Override a key: --set orbit.eccentricity=0.01 (repeatable)");
  CLI::Option* interval_flag = cmd->add_option(
      "--interval-s", o->interval_s,
      "Row spacing [s], in (0, duration_s] (default: output.log_interval_s, or step_s when that is 0)");
  cmd->add_option("--output", o->output, "CSV file (default stdout); appears only when complete");
  cmd->footer(
      "Columns: time_s, utc, position [km] and velocity [km/s] in the inertial frame I (for a TLE: TEME)\n"
      "and in the Earth-fixed frame E (one GMST rotation), WGS-84 latitude/longitude [deg], height [km],\n"
      "the Sun from the Earth's centre in I [km] (low-precision ephemeris, mean equator and equinox of date,\n"
      "used as I) and the satellite's illuminated fraction (environment.shadow).");
  cmd->callback([o, interval_flag] {
    // Computes before it writes: Ctrl-C ends it at once (main() installs that), removing the
    // --output temporary first.
    const ScenarioConfig c = LoadScenarioConfig(o->config, o->sets);
    // Given means given: `--interval-s 0` is outside (0, duration_s], not a request for the default.
    double interval_s = o->interval_s;
    if (interval_flag->count() == 0) interval_s = c.log_interval_s > 0.0 ? c.log_interval_s : c.step_s;
    if (!(interval_s > 0.0) || !std::isfinite(interval_s) || interval_s > c.duration_s) {
      throw InputError("--interval-s = " + FormatDouble(interval_s) + ": must be in (0, duration_s = " +
                       FormatDouble(c.duration_s) + "]");
    }
    if (c.duration_s / interval_s + 1.0 > kMaxRows) {
      throw InputError("--interval-s = " + FormatDouble(interval_s) + ": more than 1e7 rows; choose a larger interval");
    }
    if (o->output.empty()) {
      std::ostringstream text;  // all or nothing on stdout too
      WriteOrbitCsv(c, interval_s, text);
      std::cout << text.str();
      return;
    }
    AtomicOutputFile file(o->output);
    WriteOrbitCsv(c, interval_s, file.stream());
    file.Commit();
  });
}

}  // namespace magsim
