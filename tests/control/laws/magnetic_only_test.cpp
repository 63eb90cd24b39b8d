// Magnetic-only control of control/laws/magnetic_only.hpp.
// Truth sources: vector identities ((m × b)·b = 0; (b × T) × b = |b|² T for T ⊥ b) checked on 10⁴
// random fields and demands to round-off; the closed form Γ_av = diag(1, 1, 0) of an equatorial
// orbit in an aligned dipole (b ∥ z_I everywhere on the equator); the averaged linear closed loop
// (an independent approximation: averaging theory) against the simulated time-varying loop of a 3U
// CubeSat with ideal rods on the rigid-body plant, for the decay rate and for the orbit-mean offset
// under a constant disturbance torque.
#include "control/laws/magnetic_only.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "control/laws/attitude_targets.hpp"
#include "control/laws/quaternion_pd.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "dynamics/rigid_body.hpp"
#include "laws_test_support.hpp"
#include "validate_message.hpp"
#include "orbits/orbit.hpp"

namespace magsim {
namespace {

constexpr double kEps = 2.220446049250313e-16;

std::string Format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

TEST(control_laws_magnetic_only, DipoleNeverMakesTorqueAlongTheField) {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> log_u(0.0, 1.0);
  double worst_parallel = 0.0, worst_perp_error = 0.0, worst_exact_error = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Vector3d b = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * 1e-5 * (1.0 + 5.0 * log_u(rng));
    const Eigen::Vector3d T = Eigen::Vector3d(g(rng), g(rng), g(rng)) * std::pow(10.0, -6.0 + 3.0 * log_u(rng));
    const Eigen::Vector3d m = MagneticOnlyDipole_B_Am2(T, b);
    const Eigen::Vector3d torque = m.cross(b);
    // (m × b)·b̂ relative to |T|: exactly 0 in exact arithmetic.
    worst_parallel = std::max(worst_parallel, std::fabs(torque.dot(b.normalized())) / T.norm());
    // The torque is the perpendicular part of the demand.
    worst_perp_error = std::max(worst_perp_error, (torque - ProjectPerpendicular(T, b)).norm() / T.norm());
    // A demand already perpendicular to b is made exactly.
    const Eigen::Vector3d T_perp = T - b * (b.dot(T) / b.squaredNorm());
    const Eigen::Vector3d exact = MagneticOnlyDipole_B_Am2(T_perp, b).cross(b);
    worst_exact_error = std::max(worst_exact_error, (exact - T_perp).norm() / T.norm());
    // Minimal dipole: m ⊥ b and |m| = |T_⊥| / |b|.
    EXPECT_LT(std::fabs(m.dot(b)) / (m.norm() * b.norm()), 8 * kEps);
  }
  EXPECT_LT(worst_parallel, 8 * kEps);
  EXPECT_LT(worst_perp_error, 8 * kEps);
  EXPECT_LT(worst_exact_error, 8 * kEps);
  RecordProperty("worst_parallel_over_eps", Format(worst_parallel / kEps));
}

TEST(control_laws_magnetic_only, ZeroFieldMakesNothingAndNoNaN) {
  const Eigen::Vector3d T(1e-4, -2e-4, 3e-4);
  EXPECT_EQ(MagneticOnlyDipole_B_Am2(T, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  EXPECT_EQ(ProjectPerpendicular(T, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
}

// Field samples along one orbit in the axes of an inertially fixed reference R.
std::vector<Eigen::Vector3d> FieldInReference(const CircularOrbit& orbit, const Eigen::Quaterniond& q_IR, int n) {
  std::vector<Eigen::Vector3d> b;
  const double period = 2.0 * kPi / orbit.mean_motion_rad_s();
  for (int i = 0; i < n; ++i) {
    b.push_back(q_IR.conjugate() * laws_test::AlignedDipole_I_T(orbit.At(period * i / n).r_I_m));
  }
  return b;
}

TEST(control_laws_magnetic_only, EquatorialOrbitFailsTheAveragingCondition) {
  CircularOrbitParameters p;
  p.inclination_rad = 0.0;
  const CircularOrbit orbit(p);
  const std::vector<Eigen::Vector3d> b = FieldInReference(orbit, Eigen::Quaterniond::Identity(), 360);
  const Eigen::Matrix3d G = AveragedFieldProjection(b);
  EXPECT_LT((G - Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal().toDenseMatrix()).norm(), 1e-15);
  const double n = orbit.mean_motion_rad_s();
  EXPECT_FALSE(AnalyseMagneticOnlyGains(MagneticOnlyGainsConfig{}, G, n).gamma_positive_definite);
  // Inclined orbit: every direction is controllable on average; Γ_av's trace is 2 (trace of 1 − b̂b̂ᵀ).
  p.inclination_rad = 60.0 * kDegToRad;
  const CircularOrbit inclined(p);
  const std::vector<Eigen::Vector3d> b2 = FieldInReference(inclined, Eigen::Quaterniond::Identity(), 360);
  const Eigen::Matrix3d G2 = AveragedFieldProjection(b2);
  EXPECT_NEAR(G2.trace(), 2.0, 1e-14);
  EXPECT_TRUE(AnalyseMagneticOnlyGains(MagneticOnlyGainsConfig{}, G2, n).gamma_positive_definite);
}

// The 3U CubeSat of the issue, inertially pointing, on a 500 km orbit inclined 60°, with ideal rods
// (m = b × T_c/|b|², torque m × b, no saturation) in the aligned dipole, sampled every second.
struct CubeSatLoop {
  Eigen::Matrix3d J{Eigen::Vector3d(0.03, 0.03, 0.01).asDiagonal()};
  CircularOrbit orbit{[] {
    CircularOrbitParameters p;
    p.inclination_rad = 60.0 * kDegToRad;
    p.raan_rad = 0.3;
    return p;
  }()};
  Eigen::Quaterniond q_IR{Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, -1).normalized())};
  MagneticOnlyGainsConfig gains{};
  double period_s() const { return 2.0 * kPi / orbit.mean_motion_rad_s(); }
  Eigen::Matrix3d GammaAv() const {
    const std::vector<Eigen::Vector3d> b = FieldInReference(orbit, q_IR, 3600);
    return AveragedFieldProjection(b);
  }
  /// Flies `orbits` orbits from the error rotation θ0 (about its own axis), with the constant body
  /// disturbance T_d; returns θ = 2 q_RB,vec at every second.
  std::vector<Eigen::Vector3d> Fly(const Eigen::Vector3d& theta0, const Eigen::Vector3d& T_d_B_Nm,
                                   double orbits) const {
    const QuaternionPdLaw law(gains.ToQuaternionPd(), J);
    const RigidBodyPlant plant(J);
    RigidBodyState s;
    s.q_IB = q_IR * Eigen::Quaterniond(Eigen::AngleAxisd(theta0.norm(), theta0.normalized()));
    const ReferenceAttitude ref{q_IR, Eigen::Vector3d::Zero(), false};
    const int steps = static_cast<int>(orbits * period_s());
    std::vector<Eigen::Vector3d> theta;
    theta.reserve(static_cast<std::size_t>(steps));
    for (int k = 0; k < steps; ++k) {
      const QuaternionPdOutput out = law.Evaluate(QuaternionPdInput{s.q_IB, s.w_BI_B_rad_s, 0.0, ref});
      theta.push_back(2.0 * out.q_RB.vec());
      const Eigen::Vector3d b_B = s.q_IB.conjugate() * laws_test::AlignedDipole_I_T(orbit.At(k).r_I_m);
      const Eigen::Vector3d m = MagneticOnlyDipole_B_Am2(out.T_c_B_Nm, b_B);
      s = plant.Step(s, m.cross(b_B) + T_d_B_Nm, 0.0, 1.0);
    }
    return theta;
  }
};

TEST(control_laws_magnetic_only, ResponseFollowsTheAveragedLoop) {
  const CubeSatLoop loop;
  const Eigen::Matrix3d G = loop.GammaAv();
  const MagneticOnlyAveragedAnalysis a = AnalyseMagneticOnlyGains(loop.gains, G, loop.orbit.mean_motion_rad_s());
  ASSERT_TRUE(a.gamma_positive_definite);
  // Averaged modes are the eigenvectors of J⁻¹ Γ_av J; start on the slowest one alone, where the
  // averaged loop is the scalar s̈ + ε k_v γ ṡ + (ε² k_p γ / 2) s = 0, s(0) = s0, ṡ(0) = 0.
  const Eigen::Matrix3d A = loop.J.inverse() * G * loop.J;
  Eigen::EigenSolver<Eigen::Matrix3d> eig(A);
  int slowest = 0;
  for (int i = 1; i < 3; ++i) {
    if (eig.eigenvalues()[i].real() < eig.eigenvalues()[slowest].real()) slowest = i;
  }
  const Eigen::Vector3d mode = eig.eigenvectors().col(slowest).real().normalized();
  ASSERT_NEAR(eig.eigenvalues()[slowest].real(), a.gamma[0], 1e-12);
  constexpr double kS0 = 5.0 * kDegToRad;
  const double wn = a.natural_frequency_rad_s[0], zeta = a.damping_ratio[0];
  const double orbits = 4.0 / a.decay_rate_1_s[0] / loop.period_s();  // four time constants
  const std::vector<Eigen::Vector3d> theta = loop.Fly(kS0 * mode, Eigen::Vector3d::Zero(), orbits);
  // Orbit means of the simulated s = mode·θ against the orbit means of the averaged solution.
  const int per_orbit = static_cast<int>(loop.period_s());
  double worst = 0.0;
  for (std::size_t start = 0; start + static_cast<std::size_t>(per_orbit) <= theta.size(); start += per_orbit) {
    double sim = 0.0, model = 0.0;
    for (int k = 0; k < per_orbit; ++k) {
      const double t = static_cast<double>(start) + k;
      sim += mode.dot(theta[start + static_cast<std::size_t>(k)]);
      const double wd = wn * std::sqrt(std::fabs(1.0 - zeta * zeta));
      model += zeta < 1.0 ? kS0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t))
                          : kS0 * std::exp(-zeta * wn * t) * (std::cosh(wd * t) + zeta * wn / wd * std::sinh(wd * t));
    }
    worst = std::max(worst, std::fabs(sim - model) / per_orbit / kS0);
  }
  RecordProperty("worst_orbit_mean_deviation_over_s0", Format(worst));
  RecordProperty("bandwidth_to_orbit_rate", Format(a.bandwidth_to_orbit_rate));
  // Measured 0.35 % of s0 at the default ratio max ω_n / n = 0.084 (0.63 % at ε = 0.4, ratio 0.34;
  // 0.17 % at ε = 0.025, ratio 0.021).
  EXPECT_LT(a.bandwidth_to_orbit_rate, 0.1);
  EXPECT_LT(worst, 0.01);
}

TEST(control_laws_magnetic_only, UnderAConstantDisturbanceItPointsOnlyOnAverage) {
  const CubeSatLoop loop;
  const Eigen::Matrix3d G = loop.GammaAv();
  const QuaternionPdConfig pd = loop.gains.ToQuaternionPd();
  const Eigen::Matrix3d K = pd.k_1_s2 * loop.J;
  const Eigen::Vector3d T_d(4e-12, -3e-12, 2e-12);  // [N·m]
  // Averaged balance at rest: 0 = Γ_av (−K θ/2) + T_d  →  θ = 2 K⁻¹ Γ_av⁻¹ T_d.
  const Eigen::Vector3d theta_avg = 2.0 * K.inverse() * G.inverse() * T_d;
  const std::vector<Eigen::Vector3d> theta = loop.Fly(Eigen::Vector3d(1e-4, 0, 0), T_d, 16.0);
  const int per_orbit = static_cast<int>(loop.period_s());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  const std::size_t from = theta.size() - 3 * static_cast<std::size_t>(per_orbit);
  for (std::size_t k = from; k < theta.size(); ++k) mean += theta[k];
  mean /= static_cast<double>(theta.size() - from);
  double swing = 0.0;
  for (std::size_t k = from; k < theta.size(); ++k) swing = std::max(swing, (theta[k] - mean).norm());
  RecordProperty("offset_deg", Format(theta_avg.norm() * kRadToDeg));
  RecordProperty("mean_error_over_averaged", Format((mean - theta_avg).norm() / theta_avg.norm()));
  RecordProperty("swing_over_offset", Format(swing / theta_avg.norm()));
  // Measured: mean within 2.6 % of the averaged 1.8° offset.
  EXPECT_LT((mean - theta_avg).norm(), 0.05 * theta_avg.norm());
  // The known limit: the attitude keeps swinging about the mean offset along the orbit (measured
  // 0.68 % of the offset; a loop that could make the torque along b would settle to a constant).
  EXPECT_GT(swing, 1e-3 * theta_avg.norm());
}

TEST(control_laws_magnetic_only, GainsAreValidatedWithTheFieldNamed) {
  using laws_test::NamesField;
  const auto message = [](const MagneticOnlyGainsConfig& c) { return laws_test::ValidateMessage(c); };
  MagneticOnlyGainsConfig c;
  EXPECT_EQ(message(c), "accepted");
  c.epsilon = 1.5;
  EXPECT_EQ(message(c), "epsilon: must be in (0, 1]");
  c = MagneticOnlyGainsConfig{};
  c.k_p_1_s2 = 0.0;
  EXPECT_TRUE(NamesField(message(c), "k_p_1_s2"));
  c = MagneticOnlyGainsConfig{};
  c.k_v_1_s = std::nan("");
  EXPECT_TRUE(NamesField(message(c), "k_v_1_s"));
}

}  // namespace
}  // namespace magsim
