#pragma once
/// SGP4, the near-Earth analytic propagator of NORAD element sets: Hoots & Roehrich, Spacetrack
/// Report No. 3 (1980), Section 6, as revised by Vallado, Crawford, Hujsak & Kelso, "Revisiting
/// Spacetrack Report #3", AIAA 2006-6753 (Sections III–IV): Kozai → Brouwer mean motion, the
/// perigee-dependent s and q0 (perigee < 156 km, < 98 km), the simplified drag below 220 km, the
/// e < 1e-4 drop of the C3/M-cofactor terms, Kepler's equation by Newton with a ±0.95 step clamp,
/// the short-period J2 terms, the 1.5e-12 guard of the (1 + cos i) divisor, and the error codes.
/// Constants: WGS-72 (μ = 398600.8 km³/s², R = 6378.135 km, J2 = 0.001082616, J3 = −0.00000253881,
/// J4 = −0.00000165597) as the paper's verification set uses them.
///
/// Frame: TEME (true equator, mean equinox of date). magsim's inertial frame I is related to the
/// Earth-fixed frame by the GMST rotation alone (docs/conventions.md), which is exactly TEME → PEF,
/// so r_TEME is used as r_I. Neglected by that identification: the equation of the equinoxes
/// (GAST − GMST ≤ 1.2 s of rotation), polar motion and UT1 − UTC (< 0.9 s).
///
/// Deep-space sets (2π / n ≥ 225 min, SDP4) are refused with InputError: not implemented.
/// Accuracy: agrees with the verification ephemerides (tcppver.out) to 1 mm / 1 mm/s (tested).
#include <Eigen/Core>

#include "orbits/tle.hpp"

namespace magsim {

/// Error codes of Vallado et al. (2006), sgp4 "error" (0 = none).
enum class Sgp4Error {
  kNone = 0,
  kMeanEccentricity = 1,       ///< mean e ≥ 1 or < −0.001 (drag drove it out of range)
  kMeanMotion = 2,             ///< mean motion ≤ 0
  kPerturbedEccentricity = 3,  ///< perturbed e outside [0, 1] (SDP4 only)
  kSemiLatusRectum = 4,        ///< p < 0
  kDecayed = 6,                ///< radius < 1 Earth radius: the satellite has decayed
  kNotFinite = 100,            ///< magsim's own: the formulas gave a non-finite state (degenerate input)
};
const char* Sgp4ErrorText(Sgp4Error e);

struct Sgp4State {
  Eigen::Vector3d r_TEME_km{Eigen::Vector3d::Zero()};     ///< position, TEME [km]
  Eigen::Vector3d v_TEME_km_s{Eigen::Vector3d::Zero()};   ///< velocity, TEME [km/s]
  Sgp4Error error{Sgp4Error::kNone};  ///< kDecayed still returns the (sub-surface) state
};

class Sgp4 {
 public:
  /// Initialises from a parsed set (the sgp4init of the revised code). Throws InputError naming
  /// `where` for a deep-space set (SDP4 not implemented) or an initial error (mean elements out of
  /// range, the set decayed at its epoch).
  Sgp4(const TwoLineElements& tle, const std::string& where);

  /// State at `minutes_since_epoch` (any sign). Never throws; allocation-free; errors in `error`
  /// (a non-finite state is reported as kNotFinite, never returned as kNone).
  Sgp4State Propagate(double minutes_since_epoch) const;

  const UtcTime& epoch() const { return epoch_; }
  /// Brouwer ("un-Kozai'd") mean motion [rad/min] and the semi-major axis from it [Earth radii].
  double mean_motion_rad_min() const { return no_unkozai_; }
  double semi_major_axis_earth_radii() const { return ao_; }

 private:
  UtcTime epoch_;
  // Mean elements at epoch [rad, rad/min, -] and drag.
  double inclo_, nodeo_, ecco_, argpo_, mo_, no_unkozai_, bstar_;
  // Secular rates and drag coefficients (names as in Spacetrack Report No. 3, Section 6).
  double ao_, con41_, x1mth2_, x7thm1_, cosio_, sinio_, eta_;
  double cc1_, cc4_, cc5_, d2_, d3_, d4_, delmo_, sinmao_;
  double mdot_, argpdot_, nodedot_, nodecf_, omgcof_, xmcof_, t2cof_, t3cof_, t4cof_, t5cof_;
  double xlcof_, aycof_;
  bool simplified_drag_;  ///< perigee below 220 km: only the C1 drag terms (isimp)
};

/// WGS-72 Earth radius used by SGP4 [km].
inline constexpr double kSgp4EarthRadius_km = 6378.135;

}  // namespace magsim
