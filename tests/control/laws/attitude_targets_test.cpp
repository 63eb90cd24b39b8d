// Reference attitudes of control/laws/attitude_targets.hpp.
// Truth sources: the orbital frame of orbits/ (R_OI from r and v, w_OI_O from r, v, a: a separate
// closed-form derivation); 3-2-1 offsets built independently from Eigen's AngleAxis; a central
// finite difference of q_IR(t) for the analytic two-vector rate; the geometric optimum of the
// secondary axis checked against a sweep of every rotation that keeps the primary condition.
#include "control/laws/attitude_targets.hpp"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "orbits/orbit.hpp"
#include "orbits/orbit_propagator.hpp"
#include "validate_message.hpp"

namespace magsim {
namespace {

// A few ulp of O(1) quantities after a matrix → quaternion conversion and one product.
constexpr double kRoundoff = 1e-14;

OrbitalFrame FrameOf(const CircularOrbit& orbit, double t_s) {
  const CircularOrbit::State s = orbit.At(t_s);
  return OrbitalFrame{R_OI(s.r_I_m, s.v_I_m_s), w_OI_O(orbit.mean_motion_rad_s())};
}

CircularOrbit TestOrbit() {
  CircularOrbitParameters p;
  p.altitude_m = 500e3;
  p.inclination_rad = 63.0 * kDegToRad;
  p.raan_rad = 40.0 * kDegToRad;
  p.arg_latitude_rad = 10.0 * kDegToRad;
  return CircularOrbit(p);
}

// 3-2-1 of R relative to O built from active rotations: R_BO = R1(φ) R2(θ) R3(ψ) (passive) is
// R_OB = R3(ψ)ᵀ R2(θ)ᵀ R1(φ)ᵀ, i.e. the active rotations about z by ψ, about y by θ, about x by φ.
Eigen::Quaterniond OffsetFromAngleAxis(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

TEST(control_laws_targets, OrbitalTargetWithoutOffsetIsTheOrbitalFrame) {
  const CircularOrbit orbit = TestOrbit();
  const OrbitalTarget target(OrbitalTargetConfig{});
  for (double t = 0.0; t < 6000.0; t += 517.0) {
    const OrbitalFrame frame = FrameOf(orbit, t);
    const ReferenceAttitude ref = target.At(frame);
    const Eigen::Quaterniond q_IO(Eigen::Matrix3d(frame.R_OI.transpose()));
    EXPECT_LT(ref.q_IR.angularDistance(q_IO), kRoundoff);
    EXPECT_LT((ref.w_RI_R_rad_s - frame.w_OI_O_rad_s).norm(), kRoundoff * orbit.mean_motion_rad_s());
  }
}

TEST(control_laws_targets, EulerOffsetCoversTheFullRangeAndMatchesAngleAxisConstruction) {
  const CircularOrbit orbit = TestOrbit();
  const double cases[][3] = {{0, 0, kPi},        {0, 0, -kPi},        {kPi, 0, 0},          {-kPi, 0, 0},
                             {0, kPi / 2, 0},     {0, -kPi / 2, 0},     {0.3, kPi / 2, -2.0}, {-2.9, -1.4, 3.1},
                             {1.0, 0.5, -0.25}};
  for (const auto& c : cases) {
    OrbitalTargetConfig config;
    config.roll_rad = c[0];
    config.pitch_rad = c[1];
    config.yaw_rad = c[2];
    const OrbitalTarget target(config);
    const Eigen::Quaterniond expected = OffsetFromAngleAxis(c[0], c[1], c[2]);
    EXPECT_LT(target.q_OR().angularDistance(expected), kRoundoff) << c[0] << " " << c[1] << " " << c[2];
    const OrbitalFrame frame = FrameOf(orbit, 1234.0);
    const ReferenceAttitude ref = target.At(frame);
    const Eigen::Quaterniond q_IO(Eigen::Matrix3d(frame.R_OI.transpose()));
    EXPECT_LT(ref.q_IR.angularDistance(q_IO * expected), kRoundoff);
    // The offset does not turn in O: w_RI_R is w_OI_O seen in R.
    EXPECT_LT((ref.w_RI_R_rad_s - expected.conjugate() * frame.w_OI_O_rad_s).norm(), 1e-18);
  }
}

TEST(control_laws_targets, QuaternionOffsetIsUsedAsGiven) {
  OrbitalTargetConfig config;
  config.form = OffsetForm::kQuaternion;
  config.q_OR = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.1);
  config.q_OR.coeffs() /= config.q_OR.norm() * (1.0 + 5e-7);  // user rounding within the 1e-6 rule
  const OrbitalTarget target(config);
  EXPECT_LT(target.q_OR().angularDistance(config.q_OR.normalized()), kRoundoff);
  EXPECT_NEAR(target.q_OR().norm(), 1.0, 1e-15);
}

TEST(control_laws_targets, InertialTargetIsConstantWithZeroRate) {
  InertialTargetConfig config;
  config.q_IR = Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, -2, 0.5).normalized()));
  const InertialTarget target(config);
  EXPECT_LT(target.At().q_IR.angularDistance(config.q_IR), kRoundoff);
  EXPECT_EQ(target.At().w_RI_R_rad_s, Eigen::Vector3d::Zero());
}

TEST(control_laws_targets, NadirTwoVectorTargetIsTheOrbitalFrameOnAnyOrbit) {
  // An eccentric state with an out-of-plane acceleration (a J2-like part), so the orbit plane turns:
  // the two-vector rate must contain w_OI_O's third component r (a·ĥ)/|h| as well.
  const Eigen::Vector3d r(6.9e6, 1.2e6, -0.8e6);
  const Eigen::Vector3d v(-1.1e3, 6.4e3, 3.9e3);
  const Eigen::Vector3d a = -kEarthMu_m3_s2 * r / std::pow(r.norm(), 3) + Eigen::Vector3d(2e-3, -1e-3, 5e-3);
  TwoVectorTargetConfig config;  // a_B = z_B → nadir, c_B = y_B → −orbit normal
  const TwoVectorTarget target(config);
  const ReferenceAttitude ref = target.At(NadirDirections(r, v, a));
  EXPECT_FALSE(ref.degraded);
  const Eigen::Matrix3d R = R_OI(r, v);
  const Eigen::Quaterniond q_IO(Eigen::Matrix3d(R.transpose()));
  EXPECT_LT(ref.q_IR.angularDistance(q_IO), kRoundoff);
  const Eigen::Vector3d w_expected = w_OI_O(r, v, a);
  EXPECT_LT((ref.w_RI_R_rad_s - w_expected).norm(), 1e-12 * w_expected.norm());
}

// d(t), e(t) smooth and never parallel, with exact derivatives.
PointingDirections Directions(double t) {
  constexpr double w1 = 0.013, w2 = 0.021;
  PointingDirections p;
  p.d_I = Eigen::Vector3d(2.0 * std::cos(w1 * t), 2.0 * std::sin(w1 * t), 0.7);
  p.d_dot_I_1_s = Eigen::Vector3d(-2.0 * w1 * std::sin(w1 * t), 2.0 * w1 * std::cos(w1 * t), 0.0);
  p.e_I = Eigen::Vector3d(0.4 * std::sin(w2 * t), 1.0, 3.0 * std::cos(w2 * t));
  p.e_dot_I_1_s = Eigen::Vector3d(0.4 * w2 * std::cos(w2 * t), 0.0, -3.0 * w2 * std::sin(w2 * t));
  return p;
}

TEST(control_laws_targets, TwoVectorAnalyticRateMatchesFiniteDifferenceOfTheAttitude) {
  TwoVectorTargetConfig config;
  config.primary_axis_B = Eigen::Vector3d(1.0, 0.2, -0.3);
  config.secondary_axis_B = Eigen::Vector3d(0.1, 1.0, 0.4);
  const TwoVectorTarget target(config);
  constexpr double kH_s = 1e-3;  // central difference: truncation ~ (h ω)² ≈ 1e-10 relative
  for (double t = 0.0; t < 400.0; t += 37.0) {
    const ReferenceAttitude ref = target.At(Directions(t));
    Eigen::Quaterniond q_plus = target.At(Directions(t + kH_s)).q_IR;
    Eigen::Quaterniond q_minus = target.At(Directions(t - kH_s)).q_IR;
    if (q_plus.dot(ref.q_IR) < 0) q_plus.coeffs() *= -1.0;
    if (q_minus.dot(ref.q_IR) < 0) q_minus.coeffs() *= -1.0;
    // q̇_IR = ½ q_IR ⊗ (0, w_RI_R): w_RI_R = 2 vec(q_IR* ⊗ q̇_IR).
    Eigen::Quaterniond q_dot;
    q_dot.coeffs() = (q_plus.coeffs() - q_minus.coeffs()) / (2.0 * kH_s);
    const Eigen::Vector3d w_fd = 2.0 * (ref.q_IR.conjugate() * q_dot).vec();
    EXPECT_LT((ref.w_RI_R_rad_s - w_fd).norm(), 1e-8 * w_fd.norm()) << "t = " << t;
    // Primary condition exactly.
    EXPECT_LT((ref.q_IR * config.primary_axis_B.normalized() - Directions(t).d_I.normalized()).norm(), kRoundoff);
  }
}

TEST(control_laws_targets, TwoVectorSecondaryAxisIsAsCloseAsThePrimaryConditionAllows) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  const auto random_unit = [&] { return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized(); };
  for (int trial = 0; trial < 50; ++trial) {
    TwoVectorTargetConfig config;
    config.primary_axis_B = random_unit();
    config.secondary_axis_B = random_unit();
    PointingDirections p;
    p.d_I = random_unit();
    p.e_I = random_unit();
    const TwoVectorTarget target(config);
    const ReferenceAttitude ref = target.At(p);
    const Eigen::Vector3d a = config.primary_axis_B, c = config.secondary_axis_B, d = p.d_I, e = p.e_I;
    const auto angle = [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
      return std::atan2(x.cross(y).norm(), x.dot(y));
    };
    const double achieved = angle(ref.q_IR * c, e);
    // Closed form: |∠(a, c) − ∠(d, e)|.
    EXPECT_NEAR(achieved, std::fabs(angle(a, c) - angle(d, e)), 1e-12);
    // Every other rotation that keeps a on d is ref turned about d: none does better.
    for (int k = 0; k < 360; ++k) {
      const Eigen::Quaterniond other = Eigen::AngleAxisd(k * kDegToRad, d) * ref.q_IR;
      EXPECT_GE(angle(other * c, e), achieved - 1e-12);
    }
  }
}

TEST(control_laws_targets, ParallelDirectionsAreFlaggedAndStayFinite) {
  const TwoVectorTarget target(TwoVectorTargetConfig{});
  PointingDirections p;
  p.d_I = Eigen::Vector3d(0.0, 0.0, 2.0);
  p.e_I = Eigen::Vector3d(0.0, 0.0, -5.0);
  p.d_dot_I_1_s = Eigen::Vector3d(1e-3, 0.0, 0.0);
  p.e_dot_I_1_s = Eigen::Vector3d(0.0, 1e-3, 0.0);
  const ReferenceAttitude ref = target.At(p);
  EXPECT_TRUE(ref.degraded);
  EXPECT_TRUE(ref.q_IR.coeffs().allFinite());
  EXPECT_TRUE(ref.w_RI_R_rad_s.allFinite());
  EXPECT_LT((ref.q_IR * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), kRoundoff);
  p.d_I.setZero();  // outside the precondition: still no NaN
  const ReferenceAttitude zero = target.At(p);
  EXPECT_TRUE(zero.degraded);
  EXPECT_TRUE(zero.q_IR.coeffs().allFinite() && zero.w_RI_R_rad_s.allFinite());
}

void ExpectRejected(const auto& config, const std::string& field) {
  const std::string message = laws_test::ValidateMessage(config);
  EXPECT_TRUE(laws_test::NamesField(message, field)) << message;
}

TEST(control_laws_targets, ValidateNamesTheFieldAndTheRule) {
  OrbitalTargetConfig o;
  o.pitch_rad = 1.6;
  ExpectRejected(o, "pitch_rad");
  o = OrbitalTargetConfig{};
  o.yaw_rad = std::nan("");
  ExpectRejected(o, "yaw_rad");
  o = OrbitalTargetConfig{};
  o.roll_rad = -3.2;
  ExpectRejected(o, "roll_rad");
  o = OrbitalTargetConfig{};
  o.form = OffsetForm::kQuaternion;
  o.q_OR = Eigen::Quaterniond(1.0, 0.01, 0.0, 0.0);
  ExpectRejected(o, "q_OR");
  InertialTargetConfig i;
  i.q_IR = Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0);
  ExpectRejected(i, "q_IR");
  TwoVectorTargetConfig t;
  t.secondary_axis_B = Eigen::Vector3d(0.001, 0.0, 1.0);  // 0.06° from the primary z
  ExpectRejected(t, "secondary_axis_B");
  t = TwoVectorTargetConfig{};
  t.primary_axis_B = Eigen::Vector3d::Zero();
  ExpectRejected(t, "primary_axis_B");
  EXPECT_THROW(OrbitalTarget{o}, InputError);
}

}  // namespace
}  // namespace magsim
