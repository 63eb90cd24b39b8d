#include "orbit.hpp"
#include "core/check.hpp"

#include <cmath>
#include <string>

#include <Eigen/Geometry>  // cross()

#include "core/elementary_rotations.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

void CheckAltitude(double altitude_m, const char* where) {
  if (!(altitude_m > 0.0) || !std::isfinite(altitude_m)) {
    throw InputError(std::string(where) + ": altitude_m = " + std::to_string(altitude_m) + ": must be > 0 and finite");
  }
}

double MeanMotion_rad_s(double radius_m) { return std::sqrt(kEarthMu_m3_s2 / (radius_m * radius_m * radius_m)); }

/// dΩ/dt per unit cos i for a circular orbit: −(3/2) n J2 (R_e/a)².
double J2RaanRatePerCosInclination_rad_s(double radius_m) {
  const double ratio = kWgs84SemiMajorAxis_m / radius_m;
  return -1.5 * MeanMotion_rad_s(radius_m) * kEarthJ2 * ratio * ratio;
}

}  // namespace

double SunSynchronousInclination_rad(double altitude_m) {
  CheckAltitude(altitude_m, "SunSynchronousInclination_rad");
  const double radius_m = kOrbitReferenceRadius_m + altitude_m;
  const double cos_i = (2.0 * kPi / kTropicalYear_s) / J2RaanRatePerCosInclination_rad_s(radius_m);
  if (cos_i < -1.0) {
    throw InputError("SunSynchronousInclination_rad: altitude_m = " + std::to_string(altitude_m) +
                     ": no sun-synchronous circular orbit exists at this altitude (J2 drift too weak)");
  }
  return std::acos(cos_i);
}

CircularOrbit::CircularOrbit(const CircularOrbitParameters& p) : parameters_(p) {
  CheckAltitude(p.altitude_m, "CircularOrbit");
  if (!std::isfinite(p.inclination_rad) || !std::isfinite(p.raan_rad) || !std::isfinite(p.arg_latitude_rad)) {
    throw InputError("CircularOrbit: inclination_rad, raan_rad and arg_latitude_rad must be finite");
  }
  R1_minus_inclination_ = R1(-p.inclination_rad);
  radius_m_ = kOrbitReferenceRadius_m + p.altitude_m;
  mean_motion_rad_s_ = MeanMotion_rad_s(radius_m_);
  raan_rate_rad_s_ = p.j2_raan_drift ? J2RaanRatePerCosInclination_rad_s(radius_m_) * std::cos(p.inclination_rad) : 0.0;
}

CircularOrbit::State CircularOrbit::At(double t_s) const {
  State s;
  s.arg_latitude_rad = parameters_.arg_latitude_rad + mean_motion_rad_s_ * t_s;
  s.raan_rad = parameters_.raan_rad + raan_rate_rad_s_ * t_s;
  // R_IP: node-aligned orbit-plane frame P (x = ascending node, z = orbit normal) → I.
  const Eigen::Matrix3d R_IP = R3(-s.raan_rad) * R1_minus_inclination_;
  const double cu = std::cos(s.arg_latitude_rad), su = std::sin(s.arg_latitude_rad);
  s.r_I_m = R_IP * Eigen::Vector3d(cu, su, 0.0) * radius_m_;
  // In-plane motion plus the plane's rotation about z_I at Ω̇, so that v = dr/dt exactly.
  s.v_I_m_s = R_IP * Eigen::Vector3d(-su, cu, 0.0) * (radius_m_ * mean_motion_rad_s_) +
              Eigen::Vector3d(0.0, 0.0, raan_rate_rad_s_).cross(s.r_I_m);
  return s;
}

Eigen::Matrix3d R_OI(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s) {
  const Eigen::Vector3d h_I = r_I_m.cross(v_I_m_s);
  const double h_norm = h_I.norm();
  // Internal invariant (the propagators refuse degenerate orbits): stop loudly rather than return NaN.
  MAGSIM_CHECK(h_norm > 0.0 && std::isfinite(h_norm), "R_OI: r_I and v_I are not parallel and finite");
  const Eigen::Vector3d z_O = -r_I_m.normalized();
  const Eigen::Vector3d y_O = -h_I / h_norm;
  const Eigen::Vector3d x_O = y_O.cross(z_O);
  Eigen::Matrix3d R;
  R.row(0) = x_O.transpose();
  R.row(1) = y_O.transpose();
  R.row(2) = z_O.transpose();
  return R;
}

Eigen::Vector3d w_OI_O(double mean_motion_rad_s) { return {0.0, -mean_motion_rad_s, 0.0}; }

}  // namespace magsim
