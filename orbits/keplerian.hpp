#pragma once
/// Osculating Keplerian elements and their numerical propagation with point-mass gravity plus J2.
///
/// Frame I as in orbits/orbit.hpp (z = Earth spin axis). Constants: μ = kEarthMu_m3_s2,
/// R_e = kWgs84SemiMajorAxis_m, J2 = kEarthJ2 (docs/conventions.md "Constants").
///
/// Equations of motion (the zonal J2 term of the geopotential, e.g. Vallado, Fundamentals of
/// Astrodynamics and Applications, ch. 8):
///   r̈ = −μ r / |r|³ − (3/2) J2 μ R_e² / |r|⁵ · [x (1 − 5 z²/r²), y (1 − 5 z²/r²), z (3 − 5 z²/r²)].
/// Integrator: Boost.Odeint's classical RK4 with equal substeps of at most kMaxOrbitStep_s, its own
/// step whatever the caller's sampling; RK4's global error at 0.5 s is ~1e-11 of the radius per orbit
/// (energy conserved to < 1e-10 over 10 orbits, tested).
#include <array>

#include <Eigen/Core>

namespace magsim {

struct KeplerianElements {
  double semi_major_axis_m{6878137.0};  ///< a [m]
  double eccentricity{0.0};             ///< e [-], 0 ≤ e < 1
  double inclination_rad{0.0};          ///< i [rad]
  double raan_rad{0.0};                 ///< Ω [rad]
  double arg_perigee_rad{0.0};          ///< ω [rad]
  double true_anomaly_rad{0.0};         ///< ν [rad]
};

/// Position and velocity in I of the osculating elements (two-body conic). Never throws;
/// precondition 0 ≤ e < 1, a > 0 (validated on input).
void ElementsToState(const KeplerianElements& k, Eigen::Vector3d& r_I_m, Eigen::Vector3d& v_I_m_s);

/// True anomaly from the mean anomaly: Kepler's equation M = E − e sin E by Newton (to 1e-15 rad),
/// then ν = 2 atan2(√(1+e) sin(E/2), √(1−e) cos(E/2)). Precondition 0 ≤ e < 1.
double TrueFromMeanAnomaly_rad(double mean_anomaly_rad, double eccentricity);

/// Point-mass plus (when `with_j2`) J2 acceleration in I at r_I [m/s²] (equation in the header).
Eigen::Vector3d GravityAcceleration_I_m_s2(const Eigen::Vector3d& r_I_m, bool with_j2);

/// First-order secular J2 rates of the mean elements (Brouwer 1959; Vallado, ch. 9), p = a (1 − e²):
///   Ω̇ = −(3/2) n J2 (R_e/p)² cos i,   ω̇ = (3/4) n J2 (R_e/p)² (4 − 5 sin² i)   [rad/s].
struct J2SecularRates {
  double raan_rad_s;
  double arg_perigee_rad_s;
};
J2SecularRates J2SecularRatesOf(double semi_major_axis_m, double eccentricity, double inclination_rad);

/// Inclination [rad] whose first-order J2 node rate (above) is 2π per tropical year, for a and e.
/// Throws InputError when none exists (|cos i| > 1: the orbit is too high for J2 to turn it so fast).
double SunSynchronousInclinationOfElements_rad(double semi_major_axis_m, double eccentricity);

inline constexpr double kMaxOrbitStep_s = 0.5;

/// The orbit, integrated forward from its epoch state. At(t) for non-decreasing t continues from the
/// last state (the fast path: one RK4 step per 0.5 s); an earlier t restarts from the epoch.
class KeplerianOrbit {
 public:
  KeplerianOrbit(const KeplerianElements& elements, bool with_j2);

  struct State {
    Eigen::Vector3d r_I_m;    ///< [m]
    Eigen::Vector3d v_I_m_s;  ///< [m/s]
  };
  /// State at t_s ≥ 0 seconds after the epoch. Never throws.
  State At(double t_s);
  bool with_j2() const { return with_j2_; }

 private:
  using Vector6 = std::array<double, 6>;
  Vector6 epoch_state_;
  Vector6 state_;
  double t_s_{0.0};
  bool with_j2_;
};

}  // namespace magsim
