#pragma once
/// One interface for the three orbit types a run can fly (chosen once, at setup): the circular orbit
/// of orbits/orbit.hpp, the numerically integrated Keplerian + J2 orbit of orbits/keplerian.hpp,
/// and SGP4 from a TLE (orbits/sgp4.hpp, TEME taken as I). The loop calls At() once per step: one
/// virtual call, a few ns against the ~1 µs of a step.
///
/// The orbital frame O follows the actual r and v (R_OI of orbits/orbit.hpp). Its angular velocity
/// relative to I, with r̂ = −z_O, ĥ = r×v/|r×v| = −y_O and t̂ = ĥ × r̂ = x_O:
///   dr̂/dt = (|h|/r²) t̂   (v has no ĥ part)          ⇒  ω·ĥ = |h|/r²,  ω·t̂ = 0;
///   dĥ/dt = (r × a)_⊥ / |h|, and (r × a)·t̂ = −r (a·ĥ)  ⇒  ω·r̂ = r (a·ĥ)/|h|,
/// so w_OI_O = (0, −|h|/r², −r (a·ĥ)/|h|). The first term is the true, varying in-plane rate of an
/// eccentric orbit (= n for a circular one); the second, the turning of the orbit plane, is nonzero
/// only for an out-of-plane acceleration a (J2: ~1e-3 of n in LEO).
#include <memory>
#include <string>

#include <Eigen/Core>

#include "orbits/keplerian.hpp"
#include "orbits/orbit.hpp"
#include "orbits/sgp4.hpp"
#include "core/time.hpp"

namespace magsim {

struct OrbitState {
  Eigen::Vector3d r_I_m;        ///< position in I [m]
  Eigen::Vector3d v_I_m_s;      ///< velocity in I [m/s]
  double arg_latitude_rad;      ///< u, from the ascending node in the orbit plane (circular: u0 + n t, unwrapped) [rad]
};

/// w_OI_O from r, v and the acceleration a (all in I); formula in the header comment.
/// Precondition: r × v ≠ 0 (as for R_OI).
Eigen::Vector3d w_OI_O(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s, const Eigen::Vector3d& a_I_m_s2);

/// The shell every orbit must stay in (the circular altitude, the Keplerian perigee, every SGP4
/// state) [km]: altitude |r| − 6378.137 km strictly between 100 km (below it nothing orbits: drag
/// ends a real orbit within hours, the satellite decays) and 40 000 km (above it the field models'
/// neglected sources dominate).
inline constexpr double kMinOrbitAltitude_km = 100.0;
inline constexpr double kMaxOrbitAltitude_km = 40000.0;

/// "" when r is inside the shell, else the broken rule with the altitude, e.g. "altitude 87.2 km:
/// below the 100 km floor of the orbit shell (the orbit decays)".
std::string OrbitShellViolation(const Eigen::Vector3d& r_I_m);

/// Argument of latitude of r in the plane of r and v: atan2(r_z |h|, r·N), N = ẑ × h (node line);
/// for an equatorial orbit (N = 0) measured from x_I.
double ArgumentOfLatitude_rad(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s);

class OrbitPropagator {
 public:
  virtual ~OrbitPropagator() = default;
  /// State at t_s seconds after the run's epoch; non-decreasing t is the fast path. Throws InputError
  /// only for SGP4: an SGP4 error (decay, eccentricity out of range) or a state outside the orbit
  /// shell (OrbitShellViolation: SGP4 flies a large B* to 1e16 km without an error code), naming
  /// the satellite and the time (seconds into the run, minutes after the TLE epoch, UTC).
  virtual OrbitState At(double t_s) = 0;
  /// w_OI_O at a state this propagator returned.
  virtual Eigen::Vector3d AngularVelocity_OI_O(const OrbitState& s) const = 0;
  /// Short label for messages and summaries ("circular", "keplerian+J2", "tle (SGP4)").
  virtual std::string Label() const = 0;
};

std::unique_ptr<OrbitPropagator> MakeCircularPropagator(const CircularOrbitParameters& p);
std::unique_ptr<OrbitPropagator> MakeKeplerianPropagator(const KeplerianElements& elements, bool with_j2);
/// SGP4 from `tle`, with t = 0 at `run_epoch` (t_since = run_epoch − TLE epoch + t). `where` names
/// the TLE (the satellite) in errors. Throws InputError for deep-space sets (SDP4) and errors at the
/// TLE epoch.
std::unique_ptr<OrbitPropagator> MakeSgp4Propagator(const TwoLineElements& tle, UtcTime run_epoch,
                                                    const std::string& where);

}  // namespace magsim
