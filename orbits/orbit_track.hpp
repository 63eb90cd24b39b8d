#pragma once
/// Sampled circular-orbit tracks: the positions and frames of a circular two-body orbit at given
/// times, for the field-model studies (paper Sections 4.2-4.4) and `magsim field --recommend-degree`.
///
/// Geometry: the circular orbit of orbits/orbit.hpp (radius = 6378.137 km + altitude,
/// r_I = R3(−Ω) R1(−i) [cos u, sin u, 0]ᵀ r, u = u0 + n t), without nodal drift, sampled at once.
/// Unlike CircularOrbit it also accepts altitude 0 (a fictitious surface "orbit" used by the altitude
/// sweeps of Figs. 8-12). Earth rotation: I → E by GMST only (fieldmodels/frames.hpp).
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/time.hpp"

namespace magsim {

struct OrbitTrackSpec {
  double altitude_m{500e3};       ///< above the WGS-84 equatorial radius [m], ≥ 0
  double inclination_rad{0.0};    ///< [rad]
  double raan_rad{0.0};           ///< right ascension of the ascending node [rad]
  double arg_latitude_rad{0.0};   ///< argument of latitude at t = 0 [rad]
  UtcTime epoch;                  ///< t = 0
};

/// Positions and frames at each sample time.
struct OrbitTrack {
  OrbitTrackSpec spec;
  double radius_m{0.0};
  double mean_motion_rad_s{0.0};
  std::vector<double> time_s;
  std::vector<double> arg_latitude_rad;   ///< u(t), not wrapped
  std::vector<Eigen::Vector3d> r_E_m;     ///< ECEF position [m]
  std::vector<Eigen::Matrix3d> R_OE;      ///< ECEF → orbital frame O
  std::vector<Eigen::Matrix3d> R_IE;      ///< ECEF → inertial frame I

  std::size_t size() const { return time_s.size(); }
};

/// Throws InputError for a negative or non-finite altitude.
OrbitTrack SampleOrbitTrack(const OrbitTrackSpec& spec, std::span<const double> times_s);

/// The period 2π/n of the spec's orbit [s]; throws as SampleOrbitTrack does.
double OrbitPeriod_s(const OrbitTrackSpec& spec);

/// `count` samples t = k·step_s, k = 0 … count − 1.
std::vector<double> UniformTimes(double step_s, std::size_t count);

/// ⌈duration_s / step_s⌉: the UniformTimes count that covers `duration_s` (one more includes its end).
std::size_t StepsToCover(double duration_s, double step_s);

}  // namespace magsim
