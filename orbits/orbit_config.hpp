#pragma once
/// Section `orbit` of a scenario: its type and the keys of that type (core/schema.hpp describes them
/// once for the loader, the echoes and docs/configuration.md). t = 0 is the scenario epoch.
///   circular   altitude (radius = 6378.137 km + altitude), inclination or sun-synchronous, RAAN,
///              argument of latitude, optional secular J2 node drift (orbits/orbit.hpp);
///   keplerian  osculating elements at the epoch, integrated with point mass + J2 (orbits/keplerian.hpp);
///   tle        a two-line element set flown by SGP4 (orbits/tle.hpp, orbits/sgp4.hpp).
/// Resolve() derives what the propagators need (the sun-synchronous inclination, the Keplerian
/// elements, the parsed TLE) and checks that SGP4 can fly the set over the whole run. For keplerian
/// and tle orbits `circular` then holds the semi-major axis minus R_e and the epoch inclination and
/// RAAN: the reference circle of the simplified dipole (paper Eq. 15, a circular-orbit model).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/time.hpp"
#include "core/units.hpp"
#include "orbits/keplerian.hpp"
#include "orbits/orbit.hpp"
#include "orbits/orbit_propagator.hpp"  // kMinOrbitAltitude_km, kMaxOrbitAltitude_km: the orbit shell
#include "orbits/tle.hpp"

namespace magsim {

enum class OrbitType { kCircular, kKeplerian, kTle };
inline constexpr std::array<EnumName<OrbitType>, 3> kOrbitTypeNames{
    {{OrbitType::kCircular, "circular"}, {OrbitType::kKeplerian, "keplerian"}, {OrbitType::kTle, "tle"}}};


struct OrbitConfig {
  OrbitType type{OrbitType::kCircular};
  // circular and keplerian
  bool sun_synchronous{false};         ///< inclination from J2 instead of inclination_deg
  double inclination_rad{0.0};         ///< as given [rad]; resolved into the elements below
  bool inclination_given{false};
  double raan_rad{0.0};                ///< Ω at the epoch [rad]
  // circular
  double altitude_m{0.0};              ///< [m]
  double arg_latitude_rad{0.0};        ///< u at the epoch [rad]
  bool j2_raan_drift{false};
  // keplerian
  double eccentricity{0.0};            ///< [-]
  double semi_major_axis_m{0.0};       ///< a [m], when given
  bool semi_major_axis_given{false};
  double perigee_altitude_m{0.0};      ///< a (1 − e) − R_e [m], when given (key altitude_km)
  bool perigee_altitude_given{false};
  double arg_perigee_rad{0.0};         ///< ω [rad]
  double true_anomaly_rad{0.0};        ///< ν at the epoch [rad], when given
  bool true_anomaly_given{false};
  double mean_anomaly_rad{0.0};        ///< M at the epoch [rad], when given
  bool mean_anomaly_given{false};
  bool j2{true};                       ///< point mass + J2 (false: point mass only)
  // tle
  std::vector<std::string> tle_lines;  ///< `tle: [line1, line2]`
  bool tle_lines_given{false};
  std::string tle_file;                ///< absolute path
  bool tle_file_given{false};
  std::string tle_name;
  bool tle_name_given{false};

  // Resolved (Resolve()), not configured.
  CircularOrbitParameters circular;    ///< circular: the orbit; else the simplified dipole's reference circle
  KeplerianElements elements;          ///< keplerian: osculating elements at the epoch
  TwoLineElements tle;                 ///< tle: the element set flown
  std::string tle_where;               ///< tle: where the set came from (file and name, or the key), for messages

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Enum("type", type, kOrbitTypeNames).Doc("circular, keplerian (osculating elements + J2) or tle (SGP4)"));
    v.When(type != OrbitType::kTle, "orbit.type: circular or keplerian", [&] {
      v(Bool("sun_synchronous", sun_synchronous)
            .Doc("inclination from the first-order J2 node rate (one turn per tropical year); conflicts with inclination_deg"));
      v(Number("inclination_deg", inclination_rad).Unit(units::kDegrees).In(Range::Closed(0, 180))
            .Given(&inclination_given).Doc("inclination; required unless sun_synchronous"));
      v(Number("raan_deg", raan_rad).Unit(units::kDegrees).In(Range::Finite()).Doc("right ascension of the ascending node"));
    });
    v.When(type == OrbitType::kCircular, "orbit.type: circular", [&] {
      v(Number("altitude_km", altitude_m).Unit(units::kKilometres)
            .In(Range::Open(kMinOrbitAltitude_km, kMaxOrbitAltitude_km)).Required()
            .Doc("radius = 6378.137 km + altitude"));
      v(Number("arg_latitude_deg", arg_latitude_rad).Unit(units::kDegrees).In(Range::Finite())
            .Doc("argument of latitude at the epoch"));
      v(Bool("j2_raan_drift", j2_raan_drift).Doc("secular J2 drift of the RAAN"));
    });
    v.When(type == OrbitType::kKeplerian, "orbit.type: keplerian", [&] {
      v(Number("eccentricity", eccentricity).In(Range::Closed(0, 0.9)).Doc("e"));
      v(Number("semi_major_axis_km", semi_major_axis_m).Unit(units::kKilometres).In(Range::Finite())
            .Given(&semi_major_axis_given).Doc("a; give it or altitude_km (the perigee must be 100–40 000 km up)"));
      v(Number("altitude_km", perigee_altitude_m).Unit(units::kKilometres)
            .In(Range::Open(kMinOrbitAltitude_km, kMaxOrbitAltitude_km)).Given(&perigee_altitude_given)
            .Doc("perigee altitude a (1 − e) − 6378.137 km; give it or semi_major_axis_km"));
      v(Number("arg_perigee_deg", arg_perigee_rad).Unit(units::kDegrees).In(Range::Finite()).Doc("ω"));
      v(Number("true_anomaly_deg", true_anomaly_rad).Unit(units::kDegrees).In(Range::Finite())
            .Given(&true_anomaly_given).Doc("ν at the epoch (0 when neither anomaly is given)"));
      v(Number("mean_anomaly_deg", mean_anomaly_rad).Unit(units::kDegrees).In(Range::Finite())
            .Given(&mean_anomaly_given).Doc("M at the epoch (Kepler's equation gives ν); conflicts with true_anomaly_deg"));
      v(Bool("j2", j2).Doc("point mass + J2 (false: point mass only)"));
    });
    v.When(type == OrbitType::kTle, "orbit.type: tle", [&] {
      v(Strings("tle", tle_lines, 2).Given(&tle_lines_given).Doc("the two lines inline; or tle_file"));
      v(String("tle_file", tle_file).Path().Given(&tle_file_given)
            .Doc("a 2- or 3-line catalogue, relative to the configuration file"));
      v(String("tle_name", tle_name).Given(&tle_name_given)
            .Doc("the entry's name; required when tle_file holds several sets"));
    });
  }
  void Validate(const schema::Checker& check) const;
  /// Derives the resolved members for a run from `epoch` lasting `duration_s`; reports at this
  /// section's keys (the TLE file's own errors as "<file>:<line>: rule" after tle_file).
  void Resolve(const schema::Checker& check, UtcTime epoch, double duration_s);
};

class OrbitPropagator;
/// The propagator of a resolved orbit, with t = 0 at `epoch`. Throws InputError for a TLE that SGP4
/// cannot start (deep-space set, error at its epoch).
std::unique_ptr<OrbitPropagator> MakeOrbitPropagator(const OrbitConfig& orbit, UtcTime epoch);

}  // namespace magsim
