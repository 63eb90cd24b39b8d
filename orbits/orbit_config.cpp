#include "orbit_config.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "orbits/orbit_propagator.hpp"
#include "orbits/sgp4.hpp"

namespace magsim {
namespace {

bool PerigeeInShell(double perigee_m) {
  return perigee_m > kMinOrbitAltitude_km * 1000.0 && perigee_m < kMaxOrbitAltitude_km * 1000.0;
}

}  // namespace

void OrbitConfig::Validate(const schema::Checker& check) const {
  if (type != OrbitType::kTle) {
    if (sun_synchronous && inclination_given) {
      check.Fail("inclination_deg", "conflicts with sun_synchronous: true (set sun_synchronous: false to choose it)");
    }
    if (!sun_synchronous && !inclination_given) check.Fail("inclination_deg", "is required (or sun_synchronous: true)");
  }
  if (type == OrbitType::kKeplerian) {
    if (semi_major_axis_given == perigee_altitude_given) {
      check.Fail(semi_major_axis_given ? "altitude_km" : "semi_major_axis_km",
                 "give exactly one of semi_major_axis_km and altitude_km (of perigee) for a keplerian orbit");
    }
    if (semi_major_axis_given) {
      check.Require(PerigeeInShell(semi_major_axis_m * (1.0 - eccentricity) - kOrbitReferenceRadius_m),
                    "semi_major_axis_km", "the perigee altitude a (1 - e) - 6378.137 km must be between 100 and 40000 km");
    }
    if (true_anomaly_given && mean_anomaly_given) {
      check.Fail("mean_anomaly_deg", "conflicts with true_anomaly_deg (give one anomaly)");
    }
  }
  if (type == OrbitType::kTle) {
    if (tle_lines_given == tle_file_given) {
      check.Fail(tle_lines_given ? "tle_file" : "tle", "give exactly one of tle: [line1, line2] and tle_file (with tle_name)");
    }
    if (tle_lines_given && tle_name_given) check.Fail("tle_name", "only with tle_file");
  }
}

void OrbitConfig::Resolve(const schema::Checker& check, UtcTime epoch, double duration_s) {
  switch (type) {
    case OrbitType::kCircular: {
      circular.altitude_m = altitude_m;
      circular.raan_rad = raan_rad;
      circular.arg_latitude_rad = arg_latitude_rad;
      circular.j2_raan_drift = j2_raan_drift;
      // cos i = −(2π/year)/(1.5 n J2 (R/a)²) reaches −1 near 5980 km: above it J2 cannot turn the node
      // once a year.
      try {
        circular.inclination_rad = sun_synchronous ? SunSynchronousInclination_rad(altitude_m) : inclination_rad;
      } catch (const InputError&) {
        check.Fail("altitude_km", "no sun-synchronous circular orbit exists at this altitude (the J2 node drift is too "
                                  "weak); lower it or set sun_synchronous: false");
      }
      return;
    }
    case OrbitType::kKeplerian: {
      KeplerianElements& k = elements;
      k.eccentricity = eccentricity;
      k.semi_major_axis_m = semi_major_axis_given ? semi_major_axis_m
                                                  : (kOrbitReferenceRadius_m + perigee_altitude_m) / (1.0 - eccentricity);
      try {
        k.inclination_rad =
            sun_synchronous ? SunSynchronousInclinationOfElements_rad(k.semi_major_axis_m, k.eccentricity) : inclination_rad;
      } catch (const InputError& e) {
        check.Fail("sun_synchronous", e.what());
      }
      k.raan_rad = raan_rad;
      k.arg_perigee_rad = arg_perigee_rad;
      k.true_anomaly_rad = mean_anomaly_given ? TrueFromMeanAnomaly_rad(mean_anomaly_rad, eccentricity) : true_anomaly_rad;
      circular.altitude_m = k.semi_major_axis_m - kOrbitReferenceRadius_m;
      circular.inclination_rad = k.inclination_rad;
      circular.raan_rad = k.raan_rad;
      return;
    }
    case OrbitType::kTle:
      break;
  }
  // tle: the set must be near-Earth (SGP4; SDP4 sets are refused) and fly inside the orbit shell
  // without an SGP4 error over the whole run (checked every 60 s and at the end, so that a run almost
  // never stops half-way; the propagator checks every step as well). Errors name the satellite.
  std::string key = "tle";
  if (tle_lines_given) {
    try {
      tle = ParseTle(tle_lines[0], tle_lines[1], "line 1", "line 2");
    } catch (const InputError& e) {
      check.Fail("tle", e.what());
    }
    tle_where = "orbit.tle (catalog number " + std::to_string(tle.catalog_number) + ")";
  } else {
    key = "tle_file";
    std::shared_ptr<const TleCatalog> catalog;
    try {
      catalog = ReadTleCatalog(tle_file);  // parsed once per process while the file is unchanged
    } catch (const InputError& e) {
      check.Fail("tle_file", e.what());  // "<file>:<line>: <rule>" after the key
    }
    if (!tle_name_given && catalog->entries.size() != 1) {
      check.Fail("tle_name", "is required: " + ClipForMessage(tle_file) + " holds " +
                                 std::to_string(catalog->entries.size()) + " element sets");
    }
    try {
      tle = tle_name_given ? FindTle(*catalog, tle_name, "tle_name") : catalog->entries.front();
    } catch (const InputError& e) {
      check.Fail("tle_name", e.what());
    }
    tle_where = ClipForMessage(tle_file) + ":" + std::to_string(tle.line_number) + " (" +
                (tle.name.empty() ? "its only entry" : QuoteForMessage(tle.name)) + ", catalog number " +
                std::to_string(tle.catalog_number) + ")";
  }
  try {
    const std::unique_ptr<OrbitPropagator> orbit = MakeSgp4Propagator(tle, epoch, tle_where);
    for (double t_s = 0.0;; t_s = std::min(t_s + 60.0, duration_s)) {
      orbit->At(t_s);  // throws naming the satellite and the time
      if (t_s >= duration_s) break;
    }
    const Sgp4 sgp4(tle, tle_where);
    circular.altitude_m = sgp4.semi_major_axis_earth_radii() * kSgp4EarthRadius_km * 1000.0 - kOrbitReferenceRadius_m;
  } catch (const InputError& e) {
    check.Fail(key, e.what());
  }
  circular.inclination_rad = tle.inclination_deg * kDegToRad;
  circular.raan_rad = tle.raan_deg * kDegToRad;
}

std::unique_ptr<OrbitPropagator> MakeOrbitPropagator(const OrbitConfig& o, UtcTime epoch) {
  switch (o.type) {
    case OrbitType::kKeplerian: return MakeKeplerianPropagator(o.elements, o.j2);
    case OrbitType::kTle: return MakeSgp4Propagator(o.tle, epoch, o.tle_where);
    case OrbitType::kCircular: break;
  }
  return MakeCircularPropagator(o.circular);
}

}  // namespace magsim
