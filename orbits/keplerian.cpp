#include "keplerian.hpp"

#include <cmath>

#include <boost/numeric/odeint.hpp>

#include "core/elementary_rotations.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "orbits/orbit.hpp"

namespace magsim {

void ElementsToState(const KeplerianElements& k, Eigen::Vector3d& r_I_m, Eigen::Vector3d& v_I_m_s) {
  const double p_m = k.semi_major_axis_m * (1.0 - k.eccentricity * k.eccentricity);
  const double c = std::cos(k.true_anomaly_rad), s = std::sin(k.true_anomaly_rad);
  const double r_m = p_m / (1.0 + k.eccentricity * c);
  const double speed_scale = std::sqrt(kEarthMu_m3_s2 / p_m);
  // Perifocal frame W (x = perigee, z = orbit normal) → I: R3(−Ω) R1(−i) R3(−ω).
  const Eigen::Matrix3d R_IW = R3(-k.raan_rad) * R1(-k.inclination_rad) * R3(-k.arg_perigee_rad);
  r_I_m = R_IW * Eigen::Vector3d(r_m * c, r_m * s, 0.0);
  v_I_m_s = R_IW * Eigen::Vector3d(-speed_scale * s, speed_scale * (k.eccentricity + c), 0.0);
}

double TrueFromMeanAnomaly_rad(double mean_anomaly_rad, double e) {
  const double M = std::remainder(mean_anomaly_rad, 2.0 * kPi);
  double E = e < 0.8 ? M : (M >= 0 ? kPi : -kPi);  // a start from which Newton converges for all M
  for (int i = 0; i < 50; ++i) {
    const double step = (E - e * std::sin(E) - M) / (1.0 - e * std::cos(E));
    E -= step;
    if (std::fabs(step) < 1e-15) break;
  }
  const double nu = 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(0.5 * E), std::sqrt(1.0 - e) * std::cos(0.5 * E));
  return nu + (mean_anomaly_rad - M);  // keep the caller's whole turns
}

Eigen::Vector3d GravityAcceleration_I_m_s2(const Eigen::Vector3d& r, bool with_j2) {
  const double r2 = r.squaredNorm();
  const double inv_r = 1.0 / std::sqrt(r2);
  const double inv_r3 = inv_r * inv_r * inv_r;
  Eigen::Vector3d a = (-kEarthMu_m3_s2 * inv_r3) * r;
  if (with_j2) {
    const double z2_r2 = r.z() * r.z() / r2;
    const double k = -1.5 * kEarthJ2 * kEarthMu_m3_s2 * kWgs84SemiMajorAxis_m * kWgs84SemiMajorAxis_m * inv_r3 / r2;
    a += k * Eigen::Vector3d(r.x() * (1.0 - 5.0 * z2_r2), r.y() * (1.0 - 5.0 * z2_r2), r.z() * (3.0 - 5.0 * z2_r2));
  }
  return a;
}

J2SecularRates J2SecularRatesOf(double a_m, double e, double i_rad) {
  const double n = std::sqrt(kEarthMu_m3_s2 / (a_m * a_m * a_m));
  const double p_m = a_m * (1.0 - e * e);
  const double k = n * kEarthJ2 * (kWgs84SemiMajorAxis_m / p_m) * (kWgs84SemiMajorAxis_m / p_m);
  const double s = std::sin(i_rad);
  return {-1.5 * k * std::cos(i_rad), 0.75 * k * (4.0 - 5.0 * s * s)};
}

double SunSynchronousInclinationOfElements_rad(double a_m, double e) {
  const double cos_i = (2.0 * kPi / kTropicalYear_s) / J2SecularRatesOf(a_m, e, 0.0).raan_rad_s;
  if (cos_i < -1.0) {
    throw InputError("no sun-synchronous orbit exists for a = " + std::to_string(a_m / 1000.0) +
                     " km, e = " + std::to_string(e) + " (J2 drift too weak)");
  }
  return std::acos(cos_i);
}

KeplerianOrbit::KeplerianOrbit(const KeplerianElements& elements, bool with_j2) : with_j2_(with_j2) {
  Eigen::Vector3d r, v;
  ElementsToState(elements, r, v);
  epoch_state_ = {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
  state_ = epoch_state_;
}

KeplerianOrbit::State KeplerianOrbit::At(double t_s) {
  if (t_s < t_s_) {  // backwards: restart from the epoch (the loop never does this)
    state_ = epoch_state_;
    t_s_ = 0.0;
  }
  const double span_s = t_s - t_s_;
  if (span_s > 0.0) {
    const bool j2 = with_j2_;
    const auto rhs = [j2](const Vector6& x, Vector6& dxdt, double /*t*/) {
      const Eigen::Vector3d a = GravityAcceleration_I_m_s2(Eigen::Vector3d(x[0], x[1], x[2]), j2);
      dxdt = {x[3], x[4], x[5], a.x(), a.y(), a.z()};
    };
    // Equal substeps no longer than kMaxOrbitStep_s (the 1e-9 slack keeps 0.5 s at one substep).
    const long substeps = std::max(1L, static_cast<long>(std::ceil(span_s / kMaxOrbitStep_s - 1e-9)));
    const double h_s = span_s / static_cast<double>(substeps);
    boost::numeric::odeint::runge_kutta4<Vector6> stepper;
    for (long k = 0; k < substeps; ++k) stepper.do_step(rhs, state_, t_s_ + static_cast<double>(k) * h_s, h_s);
    t_s_ = t_s;
  }
  return {Eigen::Vector3d(state_[0], state_[1], state_[2]), Eigen::Vector3d(state_[3], state_[4], state_[5])};
}

}  // namespace magsim
