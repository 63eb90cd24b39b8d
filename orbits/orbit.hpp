#pragma once
/// Circular orbit about a spherical Earth with optional J2 secular nodal drift, and the orbital (LVLH)
/// frame O of docs/conventions.md (= the frame of paper Eq. 20).
///
/// Inertial frame I: Earth-centred, z = Earth spin axis, x = vernal equinox direction.
/// Position: r_I = R3(−Ω) R1(−i) [cos u, sin u, 0]ᵀ · radius, u = argument of latitude (paper's Θ).
/// Radius = kWgs84SemiMajorAxis_m + altitude (docs/conventions.md "Constants").
/// Accuracy: two-body circular motion; with j2_raan_drift only the secular J2 RAAN rate is added
/// (no J2 effect on the mean motion or argument of latitude, no short-period terms).
#include <Eigen/Core>

namespace magsim {

struct CircularOrbitParameters {
  double altitude_m{500e3};       ///< height above the WGS-84 equatorial radius [m]
  double inclination_rad{0.0};    ///< i [rad]
  double raan_rad{0.0};           ///< right ascension of the ascending node Ω at t = 0 [rad]
  double arg_latitude_rad{0.0};   ///< argument of latitude u at t = 0, from the ascending node [rad]
  bool j2_raan_drift{false};      ///< add the secular J2 RAAN rate (e.g. for sun-synchronous runs)
};

/// Tropical year: the period of the mean Sun's right ascension, which a sun-synchronous node follows [s].
inline constexpr double kTropicalYear_s = 365.2421897 * 86400.0;

/// Inclination [rad] of a circular sun-synchronous orbit: the J2 secular RAAN rate
/// Ω̇ = −(3/2) n J2 (R_e / a)² cos i equals 2π per tropical year (365.2421897 d), with
/// a = kWgs84SemiMajorAxis_m + altitude and R_e = kWgs84SemiMajorAxis_m.
/// Throws InputError if altitude ≤ 0 or no inclination exists (|cos i| > 1, above ≈ 5 974 km).
double SunSynchronousInclination_rad(double altitude_m);

class CircularOrbit {
 public:
  /// Throws InputError for altitude ≤ 0 or non-finite parameters.
  explicit CircularOrbit(const CircularOrbitParameters& parameters);

  struct State {
    Eigen::Vector3d r_I_m;       ///< position in I [m]
    Eigen::Vector3d v_I_m_s;     ///< velocity in I, exact time derivative of r_I (incl. nodal drift) [m/s]
    double arg_latitude_rad;     ///< u(t) = u0 + n t, not wrapped [rad]
    double raan_rad;             ///< Ω(t) = Ω0 + Ω̇ t, not wrapped [rad]
  };

  double radius_m() const { return radius_m_; }
  /// n = √(μ / a³) [rad/s]; the period is 2π / n.
  double mean_motion_rad_s() const { return mean_motion_rad_s_; }
  /// Ω̇ [rad/s]: the J2 secular rate when j2_raan_drift, else 0.
  double raan_rate_rad_s() const { return raan_rate_rad_s_; }

  State At(double t_s) const;

 private:
  CircularOrbitParameters parameters_;
  Eigen::Matrix3d R1_minus_inclination_;  ///< R1(−i), constant: computed once, not per At()
  double radius_m_;
  double mean_motion_rad_s_;
  double raan_rate_rad_s_;
};

/// R_OI (v_O = R_OI · v_I) from position and velocity; its rows are the O axes in I:
/// z_O = −r̂, y_O = −ĥ with ĥ = r × v / |r × v|, x_O = y_O × z_O (along v for a circular orbit).
/// Precondition: r and v not parallel (always true for CircularOrbit::At); checked, aborts otherwise.
Eigen::Matrix3d R_OI(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s);

/// Angular velocity of O relative to I in O axes for a circular orbit: (0, −n, 0), because O turns
/// about the orbit normal ĥ = −y_O at the mean motion n. (Ignores the ~1e-4 n nodal-drift part.)
Eigen::Vector3d w_OI_O(double mean_motion_rad_s);

}  // namespace magsim
