// Truth sources: invariants of the torque-free motion (kinetic energy, inertial angular momentum,
// |q| = 1); the analytic axisymmetric torque-free solution (body rate precesses about z_B at
// λ = (I3 − I1)/I1 · w3, attitude = rotation about H at |H|/I1 composed with body spin −λ); closed
// forms of single-axis spin-up; Euler's equations evaluated by hand for the derivative.
#include "dynamics/rigid_body.hpp"
#include "dynamics/rigid_body_batch.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "core/input_error.hpp"

namespace magsim {
namespace {

constexpr double kDt_s = 0.5;

// A full (non-diagonal) inertia: the paper's principal moments (30, 40, 20) kg·m² in axes rotated by
// an arbitrary fixed rotation, so every product of inertia is nonzero.
Eigen::Matrix3d FullInertia_kgm2() {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  return R * Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal() * R.transpose();
}

RigidBodyState Tumbling() {
  RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  s.w_BI_B_rad_s = Eigen::Vector3d(0.02, -0.03, 0.05);
  s.wheel_momentum_Nms = 0.3;
  return s;
}

TEST(dynamics_rigid_body, DerivativeMatchesEulerEquationsByHand) {
  const RigidBodyPlant plant(Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal());
  RigidBodyState s;
  // w = (1, 1, 0), h_w = 0: w × I w = (1,1,0) × (1,2,0) = (0, 0, 1) → ẇ_z = −1/3.
  s.w_BI_B_rad_s = Eigen::Vector3d(1.0, 1.0, 0.0);
  RigidBodyStateVector d = plant.Derivative(PackState(s), Eigen::Vector3d::Zero(), 0.0);
  EXPECT_DOUBLE_EQ(d[4], 0.0);
  EXPECT_DOUBLE_EQ(d[5], 0.0);
  EXPECT_DOUBLE_EQ(d[6], -1.0 / 3.0);
  // w = (1, 0, 0), h_w = 2: H = (1, 2, 0), w × H = (0, 0, 2) → ẇ_z = −2/3 (pins + h_w ŷ in H).
  s.w_BI_B_rad_s = Eigen::Vector3d(1.0, 0.0, 0.0);
  s.wheel_momentum_Nms = 2.0;
  d = plant.Derivative(PackState(s), Eigen::Vector3d(0.5, 0.0, 0.0), 0.4);
  EXPECT_DOUBLE_EQ(d[4], 0.5 / 1.0);   // external torque about x
  EXPECT_DOUBLE_EQ(d[5], 0.4 / 2.0);   // + τ_w on the body about y
  EXPECT_DOUBLE_EQ(d[6], -2.0 / 3.0);
  EXPECT_DOUBLE_EQ(d[7], -0.4);        // ḣ_w = −τ_w
}

// Truth: the general formula with the full 3×3 products, evaluated here with Eigen exactly as the
// plant's constructor prepares I⁻¹ (LLT solve). In principal axes the plant skips the products with
// the zero off-diagonal elements; adding an exact zero to a nonzero double changes no bit, so the two
// must agree bit for bit (the paper maneuver's outputs depend on it).
TEST(dynamics_rigid_body, PrincipalAxesPathEqualsTheFullProductsBitForBit) {
  const Eigen::Matrix3d J = Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal();
  const Eigen::Matrix3d J_inv = Eigen::LLT<Eigen::Matrix3d>(J).solve(Eigen::Matrix3d::Identity());
  const RigidBodyPlant plant(J);
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d w(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
    const double h = u(rng), tau = 1e-3 * u(rng);
    const Eigen::Vector3d T(1e-4 * u(rng), 1e-4 * u(rng), 1e-4 * u(rng));
    const RigidBodyStateVector x = PackState({q, w, h});
    const RigidBodyStateVector dx = plant.Derivative(x, T, tau);
    const Eigen::Vector3d H = J * w + Eigen::Vector3d(0.0, h, 0.0);
    const Eigen::Vector3d w_dot = J_inv * (T + Eigen::Vector3d(0.0, tau, 0.0) - w.cross(H));
    ASSERT_EQ(dx[4], w_dot.x()) << i;
    ASSERT_EQ(dx[5], w_dot.y()) << i;
    ASSERT_EQ(dx[6], w_dot.z()) << i;
  }
}

// Truth: RigidBodyPlant::Step applied to each body alone. The batch must give the same bits for
// every body, for a full and a principal-axes inertia, and keep the bodies set so far when it is
// resized (a loop that stops drops out of the closed loop's batch).
TEST(dynamics_rigid_body, BatchStepEqualsSingleStepsBitForBit) {
  std::mt19937_64 rng(1216);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Eigen::Matrix3d& J : {FullInertia_kgm2(), Eigen::Matrix3d(Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal())}) {
    const RigidBodyPlant plant(J);
    RigidBodyBatch batch(plant);
    for (int trial = 0; trial < 200; ++trial) {
      const std::size_t bodies = 1 + static_cast<std::size_t>(trial % 4);
      std::vector<RigidBodyState> states(bodies);
      std::vector<Eigen::Vector3d> torques(bodies);
      std::vector<double> wheel(bodies);
      batch.Resize(bodies);
      for (std::size_t i = 0; i < bodies; ++i) {
        states[i].q_IB = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
        states[i].w_BI_B_rad_s = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        states[i].wheel_momentum_Nms = u(rng);
        torques[i] = 1e-4 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        wheel[i] = 1e-3 * u(rng);
        batch.Set(i, states[i], torques[i], wheel[i]);
      }
      const std::size_t kept = trial % 3 == 0 ? (bodies + 1) / 2 : bodies;
      batch.Resize(kept);
      batch.Step(kDt_s);
      for (std::size_t i = 0; i < kept; ++i) {
        const RigidBodyState one = plant.Step(states[i], torques[i], wheel[i], kDt_s);
        const RigidBodyState many = batch.Get(i);
        for (int c = 0; c < 4; ++c) ASSERT_EQ(one.q_IB.coeffs()[c], many.q_IB.coeffs()[c]) << trial << " " << i;
        for (int c = 0; c < 3; ++c) ASSERT_EQ(one.w_BI_B_rad_s[c], many.w_BI_B_rad_s[c]) << trial << " " << i;
        ASSERT_EQ(one.wheel_momentum_Nms, many.wheel_momentum_Nms) << trial << " " << i;
      }
    }
    EXPECT_THROW(batch.Step(0.0), InputError);
  }
}

TEST(dynamics_rigid_body, TorqueFreeMotionConservesEnergyAndMomentum) {
  // RK4's local error scales as (|w| dt)⁵ (|w| dt = 0.03 here) and the error of a conserved quantity
  // grows at most linearly in the step count. Measured maxima of error/step: energy 2e-13, inertial
  // momentum 1.4e-11 (it also sees the attitude phase error). Tolerances: ~5x those per step, plus a
  // round-off floor.
  constexpr double kTolEnergyPerStep = 1e-12;
  constexpr double kTolMomentumPerStep = 1e-10;
  constexpr double kTolFloor = 1e-14;
  const RigidBodyPlant plant(FullInertia_kgm2());
  RigidBodyState s = Tumbling();
  const double energy0_J = plant.KineticEnergy_J(s);
  const Eigen::Vector3d H0_I = plant.AngularMomentum_I_Nms(s);
  const int steps = static_cast<int>(2000.0 / kDt_s);
  for (int k = 1; k <= steps; ++k) {
    s = plant.Step(s, Eigen::Vector3d::Zero(), 0.0, kDt_s);
    ASSERT_NEAR(plant.KineticEnergy_J(s) / energy0_J, 1.0, kTolFloor + kTolEnergyPerStep * k) << "step " << k;
    ASSERT_LT((plant.AngularMomentum_I_Nms(s) - H0_I).norm() / H0_I.norm(), kTolFloor + kTolMomentumPerStep * k)
        << "step " << k;
    ASSERT_NEAR(s.q_IB.norm(), 1.0, 4e-16) << "step " << k;  // renormalised: |q| − 1 is one rounding
    ASSERT_DOUBLE_EQ(s.wheel_momentum_Nms, 0.3);
  }
}

TEST(dynamics_rigid_body, AxisymmetricTorqueFreePrecessionMatchesAnalyticSolution) {
  constexpr double kIt_kgm2 = 30.0, kI3_kgm2 = 20.0;
  const RigidBodyPlant plant(Eigen::Vector3d(kIt_kgm2, kIt_kgm2, kI3_kgm2).asDiagonal());
  RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(0.8, -0.2, 0.1, 0.55).normalized();
  s.w_BI_B_rad_s = Eigen::Vector3d(0.01, 0.02, 0.05);
  const RigidBodyState s0 = s;
  const double lambda_rad_s = (kI3_kgm2 - kIt_kgm2) / kIt_kgm2 * s0.w_BI_B_rad_s.z();
  const Eigen::Vector3d H_I = plant.AngularMomentum_I_Nms(s0);
  const double precession_rad_s = H_I.norm() / kIt_kgm2;
  // Linear-in-steps RK4 budget as above. Measured maxima of error/step: rate 7.5e-15 rad/s (on
  // |w| = 0.055 rad/s), attitude 1.0e-11 rad (3.4e-8 rad after 2000 s). Tolerances ~5x.
  constexpr double kTolRatePerStep_rad_s = 5e-14, kTolAnglePerStep_rad = 5e-11;
  const int steps = static_cast<int>(2000.0 / kDt_s);
  for (int k = 1; k <= steps; ++k) {
    s = plant.Step(s, Eigen::Vector3d::Zero(), 0.0, kDt_s);
    const double t = k * kDt_s;  // integer tick count, not an accumulated sum
    const double c = std::cos(lambda_rad_s * t), sn = std::sin(lambda_rad_s * t);
    const Eigen::Vector3d w_expected(s0.w_BI_B_rad_s.x() * c - s0.w_BI_B_rad_s.y() * sn,
                                     s0.w_BI_B_rad_s.x() * sn + s0.w_BI_B_rad_s.y() * c, s0.w_BI_B_rad_s.z());
    ASSERT_LT((s.w_BI_B_rad_s - w_expected).norm(), 1e-17 + kTolRatePerStep_rad_s * k) << "t = " << t;
    const Eigen::Quaterniond q_expected = Eigen::Quaterniond(Eigen::AngleAxisd(precession_rad_s * t, H_I.normalized())) *
                                          s0.q_IB * Eigen::Quaterniond(Eigen::AngleAxisd(-lambda_rad_s * t, Eigen::Vector3d::UnitZ()));
    ASSERT_LT(s.q_IB.angularDistance(q_expected), 1e-14 + kTolAnglePerStep_rad * k) << "t = " << t;
  }
}

// Truth: the order of classic RK4. With the step halved, the global error at a fixed time falls
// by 2⁴ = 16. The reference is the same integrator at dt/64, whose own error is 16³ ≈ 4000 times
// smaller than the coarsest run's. The body tumbles fast (|w| ≈ 0.36 rad/s, full inertia, wheel
// momentum, constant torques), so truncation error dominates round-off at every step size.
TEST(dynamics_rigid_body, GlobalErrorConvergesAtFourthOrder) {
  const RigidBodyPlant plant(FullInertia_kgm2());
  RigidBodyState s0 = Tumbling();
  s0.w_BI_B_rad_s = Eigen::Vector3d(0.3, -0.05, 0.2);
  const Eigen::Vector3d T_B_Nm(0.01, -0.02, 0.005);
  constexpr double kTau_wheel_Nm = 0.003, kEnd_s = 60.0;
  const auto integrate = [&](double dt_s) {
    RigidBodyState s = s0;
    const int steps = static_cast<int>(std::lround(kEnd_s / dt_s));
    for (int k = 0; k < steps; ++k) s = plant.Step(s, T_B_Nm, kTau_wheel_Nm, dt_s);
    return s;
  };
  const RigidBodyState reference = integrate(1.0 / 64.0);
  double previous_error = 0.0;
  for (const double dt_s : {1.0, 0.5, 0.25}) {
    const RigidBodyState s = integrate(dt_s);
    const double error = (s.w_BI_B_rad_s - reference.w_BI_B_rad_s).norm() + s.q_IB.angularDistance(reference.q_IB);
    if (previous_error > 0.0) {
      const double ratio = previous_error / error;
      EXPECT_GT(ratio, 15.0) << "dt = " << dt_s << " s";  // measured 16.08 (1 → 0.5 s), 16.09 (0.5 → 0.25 s)
      EXPECT_LT(ratio, 17.0) << "dt = " << dt_s << " s";
    }
    previous_error = error;
  }
}

TEST(dynamics_rigid_body, WheelTorqueSpinsUpBodyAndConservesTotalMomentum) {
  // Principal y axis, body at rest: w stays along y (w × H = 0), so I_y ẇ_y = τ_w and ḣ_w = −τ_w
  // give exactly w_y = τ t / I_y, h_w = −τ t, and H = I_y w_y + h_w = 0.
  const RigidBodyPlant plant(Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal());
  constexpr double kTau_Nm = 0.01;
  RigidBodyState s;
  for (int k = 1; k <= 200; ++k) s = plant.Step(s, Eigen::Vector3d::Zero(), kTau_Nm, kDt_s);
  const double t_s = 200 * kDt_s;
  // The rate and h_w are sums of 200 RK4 increments (exact for constant torque): round-off only,
  // ≤ 200 steps × a few ulp of the O(1) h_w ≈ 2e-13.
  constexpr double kTolAccumulatedRoundoff = 2e-13;
  EXPECT_NEAR(s.w_BI_B_rad_s.y(), kTau_Nm * t_s / 40.0, kTolAccumulatedRoundoff);
  EXPECT_NEAR(s.wheel_momentum_Nms, -kTau_Nm * t_s, kTolAccumulatedRoundoff);
  EXPECT_LT(plant.AngularMomentum_I_Nms(s).norm(), kTolAccumulatedRoundoff);
  // Rotation angle about y = ½ (τ / I_y) t². The quaternion kinematics with a ramping rate is not
  // polynomial, so RK4 errs by O((w dt)⁵) per step (w dt ≤ 0.0125); measured 5e-12 rad, allow 1e-10.
  EXPECT_NEAR(2.0 * std::atan2(s.q_IB.y(), s.q_IB.w()), 0.5 * kTau_Nm / 40.0 * t_s * t_s, 1e-10);

  // Tumbling body with a full inertia and a varying wheel torque: H_I still conserved (measured
  // error/step 3.3e-11; same 1e-10 per step budget as the torque-free test).
  const RigidBodyPlant full(FullInertia_kgm2());
  RigidBodyState t = Tumbling();
  const Eigen::Vector3d H0_I = full.AngularMomentum_I_Nms(t);
  for (int k = 1; k <= 4000; ++k) {
    t = full.Step(t, Eigen::Vector3d::Zero(), 0.02 * std::sin(0.01 * k), kDt_s);
    ASSERT_LT((full.AngularMomentum_I_Nms(t) - H0_I).norm() / H0_I.norm(), 1e-14 + 1e-10 * k) << "step " << k;
  }
}

TEST(dynamics_rigid_body, ExternalTorqueAboutPrincipalAxis) {
  // Constant T about principal x from rest: w_x = T t / I_x, angle = ½ T t² / I_x (RK4 is exact for
  // this polynomial motion; the quaternion kinematics adds O((w dt)⁵) per step).
  const RigidBodyPlant plant(Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal());
  RigidBodyState s;
  for (int k = 0; k < 100; ++k) s = plant.Step(s, Eigen::Vector3d(3e-4, 0.0, 0.0), 0.0, kDt_s);
  const double t_s = 100 * kDt_s;
  EXPECT_NEAR(s.w_BI_B_rad_s.x(), 3e-4 * t_s / 30.0, 1e-16);
  EXPECT_NEAR(2.0 * std::atan2(s.q_IB.x(), s.q_IB.w()), 0.5 * 3e-4 / 30.0 * t_s * t_s, 1e-13);
  EXPECT_LT((plant.AngularMomentum_I_Nms(s) - Eigen::Vector3d(3e-4 * t_s, 0, 0)).norm(), 1e-15);
}

TEST(dynamics_rigid_body, RejectsInvalidInertiaAndStep) {
  Eigen::Matrix3d asymmetric = Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal();
  asymmetric(0, 1) = 1.0;
  EXPECT_THROW(RigidBodyPlant{asymmetric}, InputError);
  EXPECT_THROW(RigidBodyPlant{Eigen::Matrix3d(Eigen::Vector3d(30.0, -1.0, 20.0).asDiagonal())}, InputError);
  EXPECT_THROW(RigidBodyPlant{Eigen::Matrix3d(Eigen::Vector3d(30.0, 0.0, 20.0).asDiagonal())}, InputError);
  Eigen::Matrix3d indefinite;  // symmetric, positive diagonal, but eigenvalues 31, 29, −1
  indefinite << 15, 16, 0, 16, 15, 0, 0, 0, 29;
  EXPECT_THROW(RigidBodyPlant{indefinite}, InputError);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(2, 2) = std::nan("");
  EXPECT_THROW(RigidBodyPlant{nan}, InputError);
  EXPECT_NO_THROW(RigidBodyPlant{FullInertia_kgm2()});
  const RigidBodyPlant plant(FullInertia_kgm2());
  EXPECT_THROW(plant.Step(RigidBodyState{}, Eigen::Vector3d::Zero(), 0.0, 0.0), InputError);
}

TEST(dynamics_rigid_body, PackUnpackRoundTripIsScalarFirst) {
  const RigidBodyState s = Tumbling();
  const RigidBodyStateVector x = PackState(s);
  EXPECT_EQ(x[0], s.q_IB.w());
  EXPECT_EQ(x[1], s.q_IB.x());
  EXPECT_EQ(x[7], s.wheel_momentum_Nms);
  const RigidBodyState back = UnpackState(x);
  EXPECT_EQ(back.q_IB.coeffs(), s.q_IB.coeffs());
  EXPECT_EQ(back.w_BI_B_rad_s, s.w_BI_B_rad_s);
  EXPECT_EQ(back.wheel_momentum_Nms, s.wheel_momentum_Nms);
}

}  // namespace
}  // namespace magsim
