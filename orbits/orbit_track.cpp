#include "orbit_track.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/elementary_rotations.hpp"
#include "orbits/orbit.hpp"
#include "core/constants.hpp"
#include "fieldmodels/frames.hpp"
#include "core/input_error.hpp"

namespace magsim {

namespace {

double OrbitRadius_m(const OrbitTrackSpec& spec) {
  if (!(spec.altitude_m >= 0.0) || !std::isfinite(spec.altitude_m)) {
    throw InputError("orbit track: altitude = " + std::to_string(spec.altitude_m) + " m: must be ≥ 0 and finite");
  }
  return kOrbitReferenceRadius_m + spec.altitude_m;
}

double MeanMotion_rad_s(double radius_m) { return std::sqrt(kEarthMu_m3_s2 / (radius_m * radius_m * radius_m)); }

}  // namespace

double OrbitPeriod_s(const OrbitTrackSpec& spec) { return 2.0 * kPi / MeanMotion_rad_s(OrbitRadius_m(spec)); }

OrbitTrack SampleOrbitTrack(const OrbitTrackSpec& spec, std::span<const double> times_s) {
  OrbitTrack t;
  t.spec = spec;
  t.radius_m = OrbitRadius_m(spec);
  t.mean_motion_rad_s = MeanMotion_rad_s(t.radius_m);
  const Eigen::Matrix3d R_IP = R3(-spec.raan_rad) * R1(-spec.inclination_rad);  // orbit plane → I
  const std::size_t n = times_s.size();
  t.time_s.assign(times_s.begin(), times_s.end());
  t.arg_latitude_rad.resize(n);
  t.r_E_m.resize(n);
  t.R_OE.resize(n);
  t.R_IE.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double u = spec.arg_latitude_rad + t.mean_motion_rad_s * times_s[k];
    const Eigen::Vector3d r_I = R_IP * Eigen::Vector3d(std::cos(u), std::sin(u), 0.0) * t.radius_m;
    const Eigen::Vector3d v_dir_I = R_IP * Eigen::Vector3d(-std::sin(u), std::cos(u), 0.0);
    const Eigen::Matrix3d R_IE_k = R_IE(GreenwichMeanSiderealAngle(spec.epoch.PlusSeconds(times_s[k])));
    t.arg_latitude_rad[k] = u;
    t.R_IE[k] = R_IE_k;
    t.r_E_m[k] = R_IE_k.transpose() * r_I;
    t.R_OE[k] = R_OI(r_I, v_dir_I) * R_IE_k;
  }
  return t;
}

std::vector<double> UniformTimes(double step_s, std::size_t count) {
  std::vector<double> t(count);
  for (std::size_t k = 0; k < count; ++k) t[k] = static_cast<double>(k) * step_s;  // integer ticks, no sums
  return t;
}

std::size_t StepsToCover(double duration_s, double step_s) {
  return static_cast<std::size_t>(std::ceil(duration_s / step_s));
}

}  // namespace magsim
