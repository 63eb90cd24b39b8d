// Truth sources: two-body invariants (specific energy v²/2 − μ/r and angular momentum r × v are
// constant); the analytic two-body solution by Kepler's equation (M = M0 + n t, solved here by
// bisection, independently of the library's Newton solver); the first-order secular J2 rates
// Ω̇ = −(3/2) n J2 (R/p)² cos i and ω̇ = (3/4) n J2 (R/p)² (4 − 5 sin² i) (Brouwer 1959; Vallado,
// Fundamentals of Astrodynamics, ch. 9) evaluated here with literal constants; today's
// CircularOrbit (orbits/orbit.hpp) for e = 0 without J2; and the kinematic identity
// dR_OI/dt = −[w_OI_O ×] R_OI checked by central differences for w_OI_O.
#include "orbits/keplerian.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "orbits/orbit.hpp"
#include "orbits/orbit_propagator.hpp"
#include "core/constants.hpp"

namespace magsim {
namespace {

constexpr double kMu = 3.986004418e14, kRe = 6378137.0, kJ2 = 1.08262668e-3;

double Period_s(double a_m) { return 2.0 * kPi * std::sqrt(a_m * a_m * a_m / kMu); }

KeplerianElements Eccentric() {
  KeplerianElements k;
  k.semi_major_axis_m = 7200e3;
  k.eccentricity = 0.05;
  k.inclination_rad = 45.0 * kDegToRad;
  k.raan_rad = 30.0 * kDegToRad;
  k.arg_perigee_rad = 60.0 * kDegToRad;
  k.true_anomaly_rad = 10.0 * kDegToRad;
  return k;
}

TEST(dynamics_keplerian, TwoBodyConservesEnergyAndAngularMomentumOverTenOrbits) {
  for (double e : {0.0, 0.05, 0.3}) {
    KeplerianElements k = Eccentric();
    k.eccentricity = e;
    KeplerianOrbit orbit(k, false);
    const auto s0 = orbit.At(0.0);
    const double E0 = 0.5 * s0.v_I_m_s.squaredNorm() - kMu / s0.r_I_m.norm();
    const Eigen::Vector3d h0 = s0.r_I_m.cross(s0.v_I_m_s);
    const double T = Period_s(k.semi_major_axis_m);
    double worst_E = 0.0, worst_h = 0.0;
    for (int step = 1; step <= 10 * 100; ++step) {  // 100 samples per orbit, 10 orbits
      const auto s = orbit.At(T * step / 100.0);
      const double E = 0.5 * s.v_I_m_s.squaredNorm() - kMu / s.r_I_m.norm();
      worst_E = std::max(worst_E, std::fabs(E / E0 - 1.0));
      worst_h = std::max(worst_h, (s.r_I_m.cross(s.v_I_m_s) - h0).norm() / h0.norm());
    }
    EXPECT_LT(worst_E, 1e-10) << "e = " << e;
    EXPECT_LT(worst_h, 1e-10) << "e = " << e;
    std::printf("e = %.2f: max relative energy drift %.2e, angular momentum %.2e over 10 orbits\n", e, worst_E, worst_h);
  }
}

// E from M by bisection (monotone E − e sin E), independent of the library's Newton iteration.
double EccentricAnomalyByBisection(double M, double e) {
  double lo = M - 1.0, hi = M + 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid - e * std::sin(mid) < M ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(dynamics_keplerian, TwoBodyPositionMatchesKeplersEquation) {
  KeplerianElements k = Eccentric();
  k.eccentricity = 0.2;
  k.true_anomaly_rad = 0.0;  // at perigee: M0 = 0
  KeplerianOrbit orbit(k, false);
  const double n = std::sqrt(kMu / std::pow(k.semi_major_axis_m, 3));
  for (double t : {1234.5, 5000.0, 3.7 * Period_s(k.semi_major_axis_m), 10.2 * Period_s(k.semi_major_axis_m)}) {
    const double E = EccentricAnomalyByBisection(n * t, k.eccentricity);
    // Perifocal position from E: (a (cos E − e), a √(1−e²) sin E, 0).
    const double a = k.semi_major_axis_m, e = k.eccentricity;
    const Eigen::Vector3d r_W(a * (std::cos(E) - e), a * std::sqrt(1 - e * e) * std::sin(E), 0.0);
    const Eigen::Matrix3d R_IW = (Eigen::AngleAxisd(k.raan_rad, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(k.inclination_rad, Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(k.arg_perigee_rad, Eigen::Vector3d::UnitZ()))
                                     .toRotationMatrix();
    // RK4 at 0.5 s: ~1e-12 relative per orbit; 1 mm after 10 orbits.
    EXPECT_LT((orbit.At(t).r_I_m - R_IW * r_W).norm(), 1e-3) << "t = " << t;
  }
}

TEST(dynamics_keplerian, MeanAnomalyToTrueAnomaly) {
  for (double e : {0.0, 0.1, 0.5, 0.9}) {
    for (double M : {0.0, 0.3, 2.0, 3.1, -1.0, 7.0}) {
      const double E = EccentricAnomalyByBisection(std::remainder(M, 2 * kPi), e);
      const double nu = 2.0 * std::atan2(std::sqrt(1 + e) * std::sin(E / 2), std::sqrt(1 - e) * std::cos(E / 2));
      EXPECT_NEAR(std::remainder(TrueFromMeanAnomaly_rad(M, e) - nu, 2 * kPi), 0.0, 1e-12) << e << " " << M;
    }
  }
}

// Osculating Ω and ω from r, v (classical conversion); least-squares slope over many orbits averages
// their short-period oscillations out.
void OsculatingNodeAndPerigee(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double& raan, double& argp) {
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d node = Eigen::Vector3d::UnitZ().cross(h);
  const Eigen::Vector3d ecc = v.cross(h) / kMu - r.normalized();
  raan = std::atan2(node.y(), node.x());
  const double cos_w = node.dot(ecc) / (node.norm() * ecc.norm());
  argp = std::acos(std::clamp(cos_w, -1.0, 1.0));
  if (ecc.z() < 0) argp = 2 * kPi - argp;
}

double Slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(dynamics_keplerian, J2SecularRatesOfNodeAndPerigee) {
  const KeplerianElements k = Eccentric();
  KeplerianOrbit orbit(k, true);
  const double T = Period_s(k.semi_major_axis_m);
  std::vector<double> t, raan, argp;
  double raan_prev = 0, argp_prev = 0, raan_unwrapped = 0, argp_unwrapped = 0;
  for (int step = 0; step <= 40 * 50; ++step) {  // 40 orbits, 50 samples per orbit
    const double ts = T * step / 50.0;
    const auto s = orbit.At(ts);
    double O, w;
    OsculatingNodeAndPerigee(s.r_I_m, s.v_I_m_s, O, w);
    if (step == 0) raan_unwrapped = O, argp_unwrapped = w;
    else raan_unwrapped += std::remainder(O - raan_prev, 2 * kPi), argp_unwrapped += std::remainder(w - argp_prev, 2 * kPi);
    raan_prev = O, argp_prev = w;
    t.push_back(ts), raan.push_back(raan_unwrapped), argp.push_back(argp_unwrapped);
  }
  const double n = 2 * kPi / T, p = k.semi_major_axis_m * (1 - k.eccentricity * k.eccentricity);
  const double c = n * kJ2 * (kRe / p) * (kRe / p);
  const double raan_rate = -1.5 * c * std::cos(k.inclination_rad);
  const double argp_rate = 0.75 * c * (4 - 5 * std::pow(std::sin(k.inclination_rad), 2));
  const double raan_fit = Slope(t, raan), argp_fit = Slope(t, argp);
  std::printf("J2 secular rates [deg/day]: RAAN %.5f (formula %.5f, %+.3f %%), perigee %.5f (formula %.5f, %+.3f %%)\n",
              raan_fit * kRadToDeg * 86400, raan_rate * kRadToDeg * 86400, 100 * (raan_fit / raan_rate - 1),
              argp_fit * kRadToDeg * 86400, argp_rate * kRadToDeg * 86400, 100 * (argp_fit / argp_rate - 1));
  EXPECT_NEAR(raan_fit / raan_rate, 1.0, 0.01);
  EXPECT_NEAR(argp_fit / argp_rate, 1.0, 0.01);
  // The library's own formula is the same closed form.
  const J2SecularRates lib = J2SecularRatesOf(k.semi_major_axis_m, k.eccentricity, k.inclination_rad);
  EXPECT_NEAR(lib.raan_rad_s / raan_rate, 1.0, 1e-12);
  EXPECT_NEAR(lib.arg_perigee_rad_s / argp_rate, 1.0, 1e-12);
}

TEST(dynamics_keplerian, CircularWithoutJ2EqualsCircularOrbit) {
  const CircularOrbit circular({500e3, 97.4 * kDegToRad, 0.7, 1.3, false});
  KeplerianElements k;
  k.semi_major_axis_m = kRe + 500e3;
  k.inclination_rad = 97.4 * kDegToRad;
  k.raan_rad = 0.7;
  k.arg_perigee_rad = 0.0;
  k.true_anomaly_rad = 1.3;  // ω = 0: ν = u
  auto kepler = MakeKeplerianPropagator(k, false);
  auto today = MakeCircularPropagator({500e3, 97.4 * kDegToRad, 0.7, 1.3, false});
  for (int i = 0; i <= 10 * 12; ++i) {  // 10 orbits, every 1/12 orbit
    const double t = std::round(Period_s(k.semi_major_axis_m) * i / 12.0 * 2.0) / 2.0;  // on the 0.5 s grid
    const OrbitState a = kepler->At(t), b = today->At(t);
    EXPECT_LT((a.r_I_m - b.r_I_m).norm(), 1e-3) << t;      // RK4 error: ≪ 1 mm
    EXPECT_LT((a.v_I_m_s - b.v_I_m_s).norm(), 1e-6) << t;  // ≪ 1 µm/s
    EXPECT_NEAR(std::remainder(a.arg_latitude_rad - b.arg_latitude_rad, 2 * kPi), 0.0, 1e-9) << t;
    EXPECT_LT((kepler->AngularVelocity_OI_O(a) - today->AngularVelocity_OI_O(b)).norm(), 1e-12);
  }
  (void)circular;
}

TEST(dynamics_keplerian, SunSynchronousInclinationOfElements) {
  // e = 0 reproduces the circular-orbit function (tested in orbit_test against literal constants);
  // for e > 0 the node rate, re-evaluated here, is 2π per tropical year.
  EXPECT_NEAR(SunSynchronousInclinationOfElements_rad(kRe + 500e3, 0.0), SunSynchronousInclination_rad(500e3), 1e-14);
  const double a = 7200e3, e = 0.05;
  const double i = SunSynchronousInclinationOfElements_rad(a, e);
  const double n = std::sqrt(kMu / (a * a * a)), p = a * (1 - e * e);
  const double rate = -1.5 * n * kJ2 * (kRe / p) * (kRe / p) * std::cos(i);
  EXPECT_NEAR(rate / (2 * kPi / (365.2421897 * 86400.0)), 1.0, 1e-12);
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

TEST(dynamics_keplerian, OrbitalFrameRateMatchesFiniteDifferencesOfR_OI) {
  for (bool j2 : {false, true}) {
    KeplerianElements k = Eccentric();
    k.eccentricity = 0.1;
    auto orbit = MakeKeplerianPropagator(k, j2);
    for (double t : {600.0, 2000.0, 4100.0}) {
      const double h = 1.0;
      const OrbitState m = orbit->At(t - h), c = orbit->At(t), p = orbit->At(t + h);
      const Eigen::Matrix3d R_dot = (R_OI(p.r_I_m, p.v_I_m_s) - R_OI(m.r_I_m, m.v_I_m_s)) / (2 * h);
      const Eigen::Vector3d w = orbit->AngularVelocity_OI_O(c);
      const Eigen::Matrix3d expected = -Skew(w) * R_OI(c.r_I_m, c.v_I_m_s);
      // Central-difference truncation ~ w³h²/6 ≈ 3e-10 rad/s; the J2 plane rate is ~1e-6 rad/s.
      EXPECT_LT((R_dot - expected).norm(), 1e-9) << "j2 " << j2 << " t " << t;
      // w_x is zero by construction; the in-plane rate is the true, varying |h|/r².
      EXPECT_EQ(w.x(), 0.0);
      if (j2) EXPECT_GT(std::fabs(w.z()), 1e-7);
      else EXPECT_LT(std::fabs(w.z()), 1e-15);  // round-off only
    }
  }
}

}  // namespace
}  // namespace magsim
