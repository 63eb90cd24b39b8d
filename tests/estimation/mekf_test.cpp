// The multiplicative EKF of estimation/mekf.hpp. Truth values, each named at its test:
//  * Φ against the matrix exponential of the error dynamics (Eigen's MatrixFunctions, an independent
//    algorithm), Q against Van Loan's (1978) block-exponential integral of the continuous noise;
//  * the update against the information form P⁺⁻¹ = P⁻¹ + Hᵀ R⁻¹ H, K = P⁺ Hᵀ R⁻¹ (the same
//    Kalman update written independently);
//  * the converged covariance and RMS error against Farrenkopf's closed-form steady state of the
//    single-axis attitude-and-bias filter, derived in docs/estimation.md and cross-checked here by
//    iterating the scalar Riccati recursion;
//  * consistency: the Monte Carlo mean NEES inside the 95 % band of χ²(6M)/M (Bar-Shalom, Li &
//    Kirubarajan 2001, §5.4) when the reference vectors are exact;
//  * noise-free sensors with an exact reference: the error decays to round-off.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Cholesky>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "core/rotation_vector.hpp"
#include "core/skew.hpp"
#include "estimation/mekf.hpp"
#include "estimation/triad.hpp"
#include "estimation_test_support.hpp"
#include "input_error_message.hpp"
#include "sensors/gyro.hpp"
#include "sensors/sun_sensor.hpp"

namespace magsim {
namespace {

/// A gyro config in the datasheet units the Gyro takes, from SI σ's.
GyroConfig GyroFromSi(double sigma_v, double sigma_u, double dt_s, const Eigen::Vector3d& bias_rad_s) {
  GyroConfig c;
  c.arw_deg_per_sqrt_h = sigma_v / RadPerSqrtSFromDegPerSqrtH(1.0);
  c.rrw_deg_per_h_1p5 = sigma_u / RadPerS1p5FromDegPerH1p5(1.0);
  c.sample_period_s = dt_s;
  for (int i = 0; i < 3; ++i) c.initial_bias_deg_h[static_cast<std::size_t>(i)] = bias_rad_s[i] / RadPerSFromDegPerH(1.0);
  return c;
}

Matrix6d RandomCovariance(RandomStream& rng, double attitude_sigma, double bias_sigma) {
  Matrix6d A;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) A(i, j) = rng.Gaussian() * (i < 3 ? attitude_sigma : bias_sigma);
  return A * A.transpose() / 6.0 + 1e-3 * Eigen::Vector<double, 6>(attitude_sigma * attitude_sigma, attitude_sigma * attitude_sigma,
                                                                   attitude_sigma * attitude_sigma, bias_sigma * bias_sigma,
                                                                   bias_sigma * bias_sigma, bias_sigma * bias_sigma)
                                                      .asDiagonal()
                                                      .toDenseMatrix();
}

TEST(estimation_mekf, CovariancePropagationIsTheMatrixExponentialOfTheErrorDynamics) {
  // No process noise: P₁ = Φ P₀ Φᵀ with Φ = exp(F Δt), F = [[−[ω̂×], −I], [0, 0]]. Rates give
  // |ω̂| Δt = 0.15 (closed forms) and 2e-4 (Taylor series).
  RandomStream rng(31, "mekf");
  MekfConfig c;
  c.gyro_arw_rad_per_sqrt_s = 0.0;
  c.gyro_rrw_rad_per_s_1p5 = 0.0;
  for (const double scale : {1.0, 1.0 / 750.0}) {
    Mekf filter(c);
    const Eigen::Vector3d bias(0.01, -0.02, 0.005);
    const Matrix6d P0 = RandomCovariance(rng, 0.01, 1e-4);
    filter.Initialise(test::RandomRotation(rng), bias, P0);
    const Eigen::Vector3d w_hat = scale * Eigen::Vector3d(0.2, -0.15, 0.1) / std::sqrt(0.0725) * 0.3;
    const double dt = 0.5;
    ASSERT_TRUE(filter.Propagate(w_hat + bias, dt));
    Matrix6d F = Matrix6d::Zero();
    F.topLeftCorner<3, 3>() = -Skew(w_hat);
    F.topRightCorner<3, 3>() = -Eigen::Matrix3d::Identity();
    const Matrix6d Phi = (F * dt).exp();
    const Matrix6d expected = Phi * P0 * Phi.transpose();
    EXPECT_LT((filter.covariance() - expected).norm(), 1e-14 * expected.norm()) << scale;
  }
}

TEST(estimation_mekf, ProcessNoiseAtRestIsVanLoansIntegral) {
  // Van Loan (1978): exp([[−F, G Qc Gᵀ], [0, Fᵀ]] Δt) = [[·, Φ⁻¹ Q], [0, Φᵀ]], so Q = Φ · (upper right
  // block). At ω̂ = 0 the filter's Q is that integral exactly; Qc = diag(σ_v² I, σ_u² I), G = diag(−I, I).
  MekfConfig c;
  c.gyro_arw_rad_per_sqrt_s = 3e-5;
  c.gyro_rrw_rad_per_s_1p5 = 2e-7;
  Mekf filter(c);
  const Eigen::Vector3d bias(1e-3, 0, -2e-3);
  filter.Initialise(Eigen::Quaterniond::Identity(), bias, Matrix6d::Zero());
  const double dt = 2.0;
  ASSERT_TRUE(filter.Propagate(bias, dt));  // ω̂ = 0
  Matrix6d F = Matrix6d::Zero();
  F.topRightCorner<3, 3>() = -Eigen::Matrix3d::Identity();
  Matrix6d Qc = Matrix6d::Zero();
  Qc.topLeftCorner<3, 3>() = c.gyro_arw_rad_per_sqrt_s * c.gyro_arw_rad_per_sqrt_s * Eigen::Matrix3d::Identity();
  Qc.bottomRightCorner<3, 3>() = c.gyro_rrw_rad_per_s_1p5 * c.gyro_rrw_rad_per_s_1p5 * Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 12, 12> M = Eigen::Matrix<double, 12, 12>::Zero();
  M.topLeftCorner<6, 6>() = -F * dt;
  M.topRightCorner<6, 6>() = Qc * dt;  // G Qc Gᵀ = Qc for G = diag(−I, I)
  M.bottomRightCorner<6, 6>() = F.transpose() * dt;
  const Eigen::Matrix<double, 12, 12> E = M.exp();
  const Matrix6d Q = E.bottomRightCorner<6, 6>().transpose() * E.topRightCorner<6, 6>();
  EXPECT_LT((filter.covariance() - Q).norm(), 1e-12 * Q.norm());
}

TEST(estimation_mekf, AttitudePropagationIsExactForAConstantRate) {
  // Ideal gyro, constant rate: q(T) = q₀ ⊗ exp(ω T / 2) after 1000 steps of 0.1 s.
  MekfConfig c;
  Mekf filter(c);
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(0.2, 0.4, -0.1, 0.9).normalized();
  filter.Initialise(q0, Eigen::Vector3d::Zero(), 1e-6 * Matrix6d::Identity());
  const Eigen::Vector3d w(0.03, -0.05, 0.02);
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(filter.Propagate(w, 0.1));
  const Eigen::Quaterniond expected = q0 * QuaternionFromRotationVector(w * 100.0);
  EXPECT_LT(filter.q_IB().angularDistance(expected), 1e-13);
  EXPECT_LT((filter.Estimate().w_BI_B_rad_s - w).norm(), 1e-18);
}

TEST(estimation_mekf, VectorUpdateEqualsTheInformationForm) {
  RandomStream rng(32, "mekf");
  Mekf filter(MekfConfig{});
  const Eigen::Quaterniond q0 = test::RandomRotation(rng);
  const Eigen::Vector3d bias0(1e-4, -2e-4, 3e-4);
  const Matrix6d P0 = RandomCovariance(rng, 0.02, 1e-4);
  filter.Initialise(q0, bias0, P0);
  const Eigen::Vector3d r = test::RandomUnitVector(rng);
  const Eigen::Vector3d b_est = q0.conjugate() * r;
  const Eigen::Vector3d b_meas = test::NoisyUnitVector(b_est, 0.01, rng);
  const double sigma = 5e-3;
  ASSERT_TRUE(filter.UpdateVector({b_meas, r, sigma}));
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.leftCols<3>() = Skew(b_est);
  const Matrix6d P_info = (P0.inverse() + H.transpose() * H / (sigma * sigma)).inverse();
  EXPECT_LT((filter.covariance() - P_info).norm(), 1e-10 * P_info.norm());
  const Vector6d dx = P_info * H.transpose() * (b_meas - b_est) / (sigma * sigma);
  const Eigen::Quaterniond q_expected = q0 * QuaternionFromRotationVector(dx.head<3>());
  EXPECT_LT(filter.q_IB().angularDistance(q_expected), 1e-12);
  EXPECT_LT((filter.bias_rad_s() - (bias0 + dx.tail<3>())).norm(), 1e-12 * dx.tail<3>().norm());
}

TEST(estimation_mekf, MagnetometerUpdateAddsTheModelErrorInQuadrature) {
  RandomStream rng(33, "mekf");
  MekfConfig c;
  c.magnetometer_model_error_sigma_rad = 0.02;  // e.g. a degree-4 model's ~1.3° direction error
  Mekf a(c), b(c);
  const Eigen::Quaterniond q0 = test::RandomRotation(rng);
  const Matrix6d P0 = RandomCovariance(rng, 0.05, 1e-4);
  a.Initialise(q0, Eigen::Vector3d::Zero(), P0);
  b.Initialise(q0, Eigen::Vector3d::Zero(), P0);
  const Eigen::Vector3d r = test::RandomUnitVector(rng);
  const Eigen::Vector3d meas = test::NoisyUnitVector(q0.conjugate() * r, 0.03, rng);
  ASSERT_TRUE(a.UpdateMagnetometer({meas, r, 0.01}));
  ASSERT_TRUE(b.UpdateVector({meas, r, std::hypot(0.01, 0.02)}));
  EXPECT_EQ(a.covariance(), b.covariance());
  EXPECT_EQ(a.q_IB().coeffs(), b.q_IB().coeffs());
}

TEST(estimation_mekf, InvalidInputsChangeNothingAndReturnFalse) {
  Mekf filter(MekfConfig{});
  const VectorObservation good{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 1e-3};
  EXPECT_FALSE(filter.Propagate(Eigen::Vector3d::Zero(), 1.0));  // uninitialised
  EXPECT_FALSE(filter.UpdateVector(good));
  EXPECT_FALSE(filter.Estimate().valid);
  EXPECT_FALSE(filter.ErrorAgainst(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()).valid);
  const Matrix6d P0 = 1e-4 * Matrix6d::Identity();
  filter.Initialise(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), P0);
  const double nan = std::nan("");
  EXPECT_FALSE(filter.Propagate(Eigen::Vector3d(nan, 0, 0), 1.0));
  EXPECT_FALSE(filter.Propagate(Eigen::Vector3d::Zero(), 0.0));
  EXPECT_FALSE(filter.Propagate(Eigen::Vector3d::Zero(), -1.0));
  EXPECT_FALSE(filter.Propagate(Eigen::Vector3d::Zero(), 101.0));
  EXPECT_FALSE(filter.UpdateVector({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 1e-3}));
  EXPECT_FALSE(filter.UpdateVector({Eigen::Vector3d::UnitX(), Eigen::Vector3d(nan, 0, 0), 1e-3}));
  EXPECT_FALSE(filter.UpdateVector({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.0}));
  EXPECT_FALSE(filter.UpdateMagnetometer({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -1e-3}));
  EXPECT_FALSE(filter.UpdateVector({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 2.0}));
  EXPECT_EQ(filter.covariance(), P0);
  EXPECT_EQ(filter.q_IB().coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_TRUE(filter.Estimate().valid);
}

TEST(estimation_mekf, TriadInitialisationUsesTheTriadAttitudeAndCovariance) {
  RandomStream rng(34, "mekf");
  MekfConfig c;
  c.initial_bias_sigma_rad_s = 2e-3;
  Mekf filter(c);
  const Eigen::Quaterniond q_IB = test::RandomRotation(rng);
  const Eigen::Vector3d r1 = test::RandomUnitVector(rng), r2 = test::RandomUnitVector(rng);
  const VectorObservation o1{test::NoisyUnitVector(q_IB.conjugate() * r1, 1e-3, rng), r1, 1e-3};
  const VectorObservation o2{test::NoisyUnitVector(q_IB.conjugate() * r2, 1e-2, rng), r2, 1e-2};
  ASSERT_TRUE(filter.InitialiseFromTriad(o1, o2));
  const AttitudeSolution triad = Triad(o1, o2);
  EXPECT_LT(filter.q_IB().angularDistance(triad.q_IB), 1e-15);
  EXPECT_EQ(filter.bias_rad_s(), Eigen::Vector3d::Zero());
  EXPECT_LT((filter.covariance().topLeftCorner<3, 3>() - triad.P_B_rad2).norm(), 1e-15 * triad.P_B_rad2.norm());  // symmetrised
  const Matrix6d P = filter.covariance();
  EXPECT_EQ(Eigen::Matrix3d(P.topRightCorner<3, 3>()), Eigen::Matrix3d::Zero());
  EXPECT_EQ(Eigen::Matrix3d(P.bottomRightCorner<3, 3>()), Eigen::Matrix3d(4e-6 * Eigen::Matrix3d::Identity()));
  // Degenerate pair: refused, the filter stays as it was.
  Mekf other(c);
  EXPECT_FALSE(other.InitialiseFromTriad(o1, {o1.b_B, o1.r_I, 1e-2}));
  EXPECT_FALSE(other.initialised());
}

TEST(estimation_mekf, ValidateNamesTheFieldAndTheRule) {
  MekfConfig c;
  EXPECT_NO_THROW(c.Validate());
  c.initial_bias_sigma_rad_s = 0.0;
  EXPECT_EQ(magsim_test::InputErrorMessage([&] { c.Validate(); }), "initial_bias_sigma_rad_s: must be in (0, 0.2] rad/s, got 0");
  c = MekfConfig{};
  c.magnetometer_model_error_sigma_rad = -0.1;
  EXPECT_THROW(c.Validate(), InputError);
  c = MekfConfig{};
  c.gyro_arw_rad_per_sqrt_s = std::nan("");
  EXPECT_THROW(c.Validate(), InputError);
}

TEST(estimation_mekf, ErrorIsTheSameForQAndMinusQ) {
  Mekf filter(MekfConfig{});
  filter.Initialise(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), 1e-4 * Matrix6d::Identity());
  const Eigen::Quaterniond q = QuaternionFromRotationVector(Eigen::Vector3d(0.01, -0.02, 0.005));
  const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
  const MekfError a = filter.ErrorAgainst(q, Eigen::Vector3d::Zero()), b = filter.ErrorAgainst(minus_q, Eigen::Vector3d::Zero());
  EXPECT_LT((a.attitude_B_rad - Eigen::Vector3d(0.01, -0.02, 0.005)).norm(), 1e-17);
  EXPECT_LT((b.attitude_B_rad - a.attitude_B_rad).norm(), 1e-17);
  // NEES by hand: P = 1e-4 I, so xᵀ P⁻¹ x = |δθ|² / 1e-4.
  EXPECT_NEAR(a.nees, a.attitude_B_rad.squaredNorm() / 1e-4, 1e-12);
  EXPECT_NEAR(a.nees_attitude, a.nees, 1e-12);
}

/// Farrenkopf's steady state of the single-axis attitude-and-bias filter (one attitude measurement
/// of noise σ_n every Δt, gyro σ_v, σ_u), in Crassidis & Junkins' variables S_u = σ_u Δt^{3/2}/σ_n,
/// S_v = σ_v Δt^{1/2}/σ_n (derivation in docs/estimation.md):
///   u = S_u/2 + √(4 + S_v² + S_u²/12),  ξ = (u + √(u² − 4))/2,
///   attitude variance before the update σ_n² (ξ² − 1), after it σ_n² (1 − ξ⁻²),
///   bias variance after it (σ_n/Δt)² S_u (ξ − 1/ξ − S_u/2).
struct FarrenkopfSteadyState {
  double attitude_pre_rad2, attitude_post_rad2, bias_post_rad2_s2;
};
FarrenkopfSteadyState Farrenkopf(double sigma_v, double sigma_u, double sigma_n, double dt) {
  const double Su = sigma_u * std::pow(dt, 1.5) / sigma_n, Sv = sigma_v * std::sqrt(dt) / sigma_n;
  const double u = 0.5 * Su + std::sqrt(4.0 + Sv * Sv + Su * Su / 12.0);
  const double xi = 0.5 * (u + std::sqrt(u * u - 4.0));
  const double n2 = sigma_n * sigma_n;
  return {n2 * (xi * xi - 1.0), n2 * (1.0 - 1.0 / (xi * xi)), n2 / (dt * dt) * Su * (xi - 1.0 / xi - 0.5 * Su)};
}

TEST(estimation_mekf, FarrenkopfClosedFormEqualsTheIteratedRiccatiRecursion) {
  // The scalar two-state filter iterated to convergence (Φ = [[1, −Δt], [0, 1]], the Q above, H = [1 0]).
  for (const auto& p : std::vector<std::array<double, 4>>{{1e-4, 1e-6, 1e-3, 1.0}, {3e-7, 3e-10, 1e-3, 1.0}, {1e-3, 1e-5, 1e-2, 0.5}}) {
    const double sv = p[0], su = p[1], sn = p[2], dt = p[3];
    Eigen::Matrix2d Phi, Q, P = Eigen::Vector2d(1.0, 1e-4).asDiagonal();
    Phi << 1, -dt, 0, 1;
    Q << sv * sv * dt + su * su * dt * dt * dt / 3, -su * su * dt * dt / 2, -su * su * dt * dt / 2, su * su * dt;
    Eigen::Matrix2d M = P;
    for (int k = 0; k < 300000; ++k) {
      M = Phi * P * Phi.transpose() + Q;
      const Eigen::Vector2d K = M.col(0) / (M(0, 0) + sn * sn);
      P = M - K * M.row(0);
    }
    const FarrenkopfSteadyState f = Farrenkopf(sv, su, sn, dt);
    EXPECT_NEAR(M(0, 0) / f.attitude_pre_rad2, 1.0, 1e-8);
    EXPECT_NEAR(P(0, 0) / f.attitude_post_rad2, 1.0, 1e-8);
    EXPECT_NEAR(P(1, 1) / f.bias_post_rad2_s2, 1.0, 1e-8);
  }
}

TEST(estimation_mekf, SteadyStateMatchesFarrenkopfsSingleAxisClosedForm) {
  // At rest (ω = 0) with two orthogonal vectors measured every Δt = 1 s, b₁ = x_B and b₂ = y_B, the
  // filter splits into three single-axis filters: b₁ informs about y and z, b₂ about x and z, so the
  // attitude-sensor noise per axis is σ_n = σ, σ, σ/√2. Gyro σ_v = 1e-4 rad/√s, σ_u = 1e-6 rad/s^1.5,
  // σ = 1e-3 rad (S_v = 0.1, S_u = 1e-3): the filter converges within minutes, and 24 h give the RMS
  // over ~10³ correlation times.
  const double sigma_v = 1e-4, sigma_u = 1e-6, sigma = 1e-3, dt = 1.0;
  RandomStream rng(35, "mekf");
  RandomStream gyro_noise(35, "gyro");
  const Eigen::Quaterniond q_true = test::RandomRotation(rng);
  Gyro gyro(GyroFromSi(sigma_v, sigma_u, dt, Eigen::Vector3d(2e-4, -1e-4, 3e-4)));
  MekfConfig c;
  c.gyro_arw_rad_per_sqrt_s = sigma_v;
  c.gyro_rrw_rad_per_s_1p5 = sigma_u;
  c.initial_bias_sigma_rad_s = 1e-3;
  Mekf filter(c);
  const Eigen::Vector3d r1 = q_true * Eigen::Vector3d::UnitX(), r2 = q_true * Eigen::Vector3d::UnitY();
  const auto observe = [&](const Eigen::Vector3d& r, const Eigen::Vector3d& b) {
    return VectorObservation{test::NoisyUnitVector(b, sigma, rng), r, sigma};
  };
  ASSERT_TRUE(filter.InitialiseFromTriad(observe(r1, Eigen::Vector3d::UnitX()), observe(r2, Eigen::Vector3d::UnitY())));
  constexpr int kSteps = 86400, kBurnIn = 3600;
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  for (int k = 1; k <= kSteps; ++k) {
    const GyroReading g = gyro.Sample(k * dt, Eigen::Vector3d::Zero(), gyro_noise);
    ASSERT_TRUE(filter.Propagate(g.w_B_rad_s, dt));
    ASSERT_TRUE(filter.UpdateVector(observe(r1, Eigen::Vector3d::UnitX())));
    ASSERT_TRUE(filter.UpdateVector(observe(r2, Eigen::Vector3d::UnitY())));
    if (k > kBurnIn) sum_sq += filter.ErrorAgainst(q_true, gyro.bias_rad_s()).attitude_B_rad.cwiseAbs2();
  }
  const std::array<double, 3> sigma_n{sigma, sigma, sigma / std::sqrt(2.0)};
  for (int axis = 0; axis < 3; ++axis) {
    const FarrenkopfSteadyState f = Farrenkopf(sigma_v, sigma_u, sigma_n[static_cast<std::size_t>(axis)], dt);
    // Covariance: the 3-axis filter's axes couple only through ω̂ (gyro noise, ≈ 1e-4 rad/s) and
    // b̂ ≠ b (≈ 3e-4 rad); measured within 1.4e-7 of the closed form (seeds 35 and 1).
    EXPECT_NEAR(filter.covariance()(axis, axis) / f.attitude_post_rad2, 1.0, 1e-5) << axis;
    EXPECT_NEAR(filter.covariance()(axis + 3, axis + 3) / f.bias_post_rad2_s2, 1.0, 1e-5) << axis;
    // The actual error's RMS over 23 h against the closed-form σ (3.2e-4 rad on x, y; 2.6e-4 on z):
    // over seeds 35 and 1–5 within 2.4 % (this seed: +1.4 % on y), tolerance 5 %.
    const double rms = std::sqrt(sum_sq[axis] / (kSteps - kBurnIn));
    EXPECT_NEAR(rms / std::sqrt(f.attitude_post_rad2), 1.0, 0.05) << axis;
  }
}

/// The p-quantile of χ² with k degrees of freedom by the Wilson–Hilferty cube-root normal
/// approximation, k (1 − 2/(9k) + z_p √(2/(9k)))³ (relative error ~1e-4 at k = 300).
double ChiSquareQuantile(double k, double z_p) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z_p * std::sqrt(a), 3);
}

/// One Monte Carlo run of a tumbling spacecraft: gyro (sensors/gyro.hpp) at 1 Hz, two vectors with
/// EXACT references every second, TRIAD initialisation; the NEES of every step into nees[k].
struct ConsistencyRun {
  double sigma_v{3e-5}, sigma_u{1e-7}, sigma_sun{2e-3}, sigma_mag{1e-2}, bias_sigma{1e-3};
  int steps{3600};
  void Run(std::uint64_t seed, std::vector<double>& nees, std::vector<double>& nees_attitude) const {
    RandomStream rng(seed, "truth");
    RandomStream gyro_noise(seed, "gyro");
    const Eigen::Vector3d bias0(bias_sigma * rng.Gaussian(), bias_sigma * rng.Gaussian(), bias_sigma * rng.Gaussian());
    Gyro gyro(GyroFromSi(sigma_v, sigma_u, 1.0, bias0));
    MekfConfig c;
    c.gyro_arw_rad_per_sqrt_s = sigma_v;
    c.gyro_rrw_rad_per_s_1p5 = sigma_u;
    c.initial_bias_sigma_rad_s = bias_sigma;
    Mekf filter(c);
    Eigen::Quaterniond q = test::RandomRotation(rng);
    const Eigen::Vector3d w = 0.02 * test::RandomUnitVector(rng);  // 1.1 °/s tumble
    const Eigen::Vector3d sun_I = test::RandomUnitVector(rng), field_I = test::RandomUnitVector(rng);
    const auto observe = [&](const Eigen::Vector3d& r, double sigma) {
      return VectorObservation{test::NoisyUnitVector(q.conjugate() * r, sigma, rng), r, sigma};
    };
    // The sun sensor is the more accurate: TRIAD's first vector.
    if (!filter.InitialiseFromTriad(observe(sun_I, sigma_sun), observe(field_I, sigma_mag))) return;
    for (int k = 0; k < steps; ++k) {
      q = (q * QuaternionFromRotationVector(w * 1.0)).normalized();
      const GyroReading g = gyro.Sample(k + 1.0, w, gyro_noise);
      filter.Propagate(g.w_B_rad_s, 1.0);
      filter.UpdateVector(observe(sun_I, sigma_sun));
      filter.UpdateMagnetometer(observe(field_I, sigma_mag));
      const MekfError e = filter.ErrorAgainst(q, gyro.bias_rad_s());
      nees[static_cast<std::size_t>(k)] += e.nees;
      nees_attitude[static_cast<std::size_t>(k)] += e.nees_attitude;
    }
  }
};

TEST(estimation_mekf, MonteCarloNeesStaysInsideIts95PercentChiSquareBand) {
  // 100 runs of 1 h at 1 Hz with exact references: gyro σ_v = 3e-5 rad/√s, σ_u = 1e-7 rad/s^1.5,
  // initial bias 1σ 1e-3 rad/s per axis, sun-like vector σ = 2e-3 rad, field-like σ = 1e-2 rad,
  // tumbling at 0.02 rad/s.
  constexpr int kRuns = 100;
  const ConsistencyRun run;
  std::vector<double> nees(static_cast<std::size_t>(run.steps), 0.0), nees_att(nees.size(), 0.0);
  for (int m = 0; m < kRuns; ++m) run.Run(static_cast<std::uint64_t>(1000 + m), nees, nees_att);
  // Consistent filter: at each step the sum over runs is χ² with 6M (3M) dof.
  const double lo = ChiSquareQuantile(6.0 * kRuns, -1.959964) / kRuns, hi = ChiSquareQuantile(6.0 * kRuns, 1.959964) / kRuns;
  const double lo3 = ChiSquareQuantile(3.0 * kRuns, -1.959964) / kRuns, hi3 = ChiSquareQuantile(3.0 * kRuns, 1.959964) / kRuns;
  int inside = 0, inside3 = 0;
  double mean = 0.0;
  for (std::size_t k = 0; k < nees.size(); ++k) {
    const double a = nees[k] / kRuns, b = nees_att[k] / kRuns;
    inside += a >= lo && a <= hi;
    inside3 += b >= lo3 && b <= hi3;
    mean += a / static_cast<double>(nees.size());
  }
  // A consistent filter has 95 % of the steps inside the band; the steps are correlated (bias errors
  // wander for hundreds of seconds), so the fraction scatters: over six sets of seeds (50 and 100
  // runs) 91 % to 99 %, this set 97.2 % (6 dof) and 96.1 % (attitude). The mean NEES over all steps
  // scattered from 5.65 to 6.19 (this set 6.05) around its expected 6.
  const double steps = static_cast<double>(nees.size());
  EXPECT_GE(inside / steps, 0.90);
  EXPECT_GE(inside3 / steps, 0.90);
  EXPECT_NEAR(mean, 6.0, 0.3);
}

TEST(estimation_mekf, NoiseFreeSensorsAndAnExactReferenceConvergeToRoundOff) {
  // The truth: a noise-free gyro with a constant bias, exact vectors with exact references. The
  // filter still assumes noise (its σ's below) and starts 5° and 0.3 °/s off.
  const Eigen::Vector3d bias_true(3e-3, -4e-3, 2e-3);
  Gyro gyro(GyroFromSi(0.0, 0.0, 1.0, bias_true));
  RandomStream rng(36, "mekf"), unused(36, "gyro");
  MekfConfig c;
  c.gyro_arw_rad_per_sqrt_s = 1e-5;
  c.gyro_rrw_rad_per_s_1p5 = 1e-7;
  Mekf filter(c);
  Eigen::Quaterniond q = test::RandomRotation(rng);
  const Eigen::Vector3d w(0.01, -0.005, 0.008);
  const Eigen::Vector3d r1 = test::RandomUnitVector(rng), r2 = test::RandomUnitVector(rng);
  Matrix6d P0 = Matrix6d::Zero();
  P0.topLeftCorner<3, 3>() = std::pow(5.0 * kDegToRad, 2) * Eigen::Matrix3d::Identity();
  P0.bottomRightCorner<3, 3>() = std::pow(6e-3, 2) * Eigen::Matrix3d::Identity();
  filter.Initialise(q * QuaternionFromRotationVector(Eigen::Vector3d(3, -4, 0).normalized() * 5.0 * kDegToRad),
                    Eigen::Vector3d::Zero(), P0);
  ASSERT_GT(filter.ErrorAgainst(q, bias_true).angle_rad, 4.9 * kDegToRad);
  // Measured: 2.5e-8 rad after 30 min, 2.2e-11 after 1 h, then round-off (≤ 2.5e-15 rad and
  // ≤ 8.5e-18 rad/s from 3 h to 6 h). Bounds: 1e-13 rad and 1e-15 rad/s from 3 h on.
  for (int k = 1; k <= 6 * 3600; ++k) {
    q = (q * QuaternionFromRotationVector(w)).normalized();
    ASSERT_TRUE(filter.Propagate(gyro.Sample(k, w, unused).w_B_rad_s, 1.0));
    ASSERT_TRUE(filter.UpdateVector({q.conjugate() * r1, r1, 1e-3}));
    ASSERT_TRUE(filter.UpdateVector({q.conjugate() * r2, r2, 3e-3}));
    if (k >= 3 * 3600) {
      const MekfError e = filter.ErrorAgainst(q, bias_true);
      ASSERT_LT(e.angle_rad, 1e-13) << k;
      ASSERT_LT(e.bias_rad_s.norm(), 1e-15) << k;
    }
  }
}

TEST(estimation_mekf, SensorChainErrorStaysInsideTheFilters3SigmaBounds) {
  // The sensors of sensors/ feeding the filter: gyro at 1 Hz (ARW 0.15 °/√h, RRW 5 °/h^1.5, 50 °/h
  // initial bias, 0.001 °/s resolution), a three-axis magnetometer (100 nT per axis on a ~40 µT field:
  // direction σ ≈ 100/40000 = 2.5 mrad, passed as σ_T/|B|) and a fine sun sensor (1 mrad per angle),
  // exact references, 6 h. A consistent filter keeps each axis inside ±3σ 99.7 % of the time; the
  // fine sensor's direction error is at most its angle σ (equal on the boresight), so the filter
  // is, if anything, conservative. Bound: ≥ 99 % of the steps, per axis (measured 99.74 %, 99.64 %,
  // 99.87 %, with final 3σ bounds 0.67, 0.75, 1.19 mrad).
  RandomStream truth(40, "truth"), gyro_noise(40, "gyro"), mag_noise(40, "magnetometer"), sun_noise(40, "fss");
  GyroConfig gc;
  gc.arw_deg_per_sqrt_h = 0.15;
  gc.rrw_deg_per_h_1p5 = 5.0;
  gc.initial_bias_deg_h = {50.0, -30.0, 40.0};
  gc.resolution_deg_s = 1e-3;
  gc.sample_period_s = 1.0;
  Gyro gyro(gc);
  FineSunSensorConfig sc;
  sc.noise_rad = 1e-3;
  sc.fov_half_angle_rad = 80.0 * kDegToRad;
  const FineSunSensor sun_sensor(sc);
  const double field_T = 40e-6, mag_noise_T = 100e-9;
  MekfConfig c;
  c.gyro_arw_rad_per_sqrt_s = gyro.arw_rad_per_sqrt_s();
  c.gyro_rrw_rad_per_s_1p5 = gyro.rrw_rad_per_s_1p5();
  c.initial_bias_sigma_rad_s = RadPerSFromDegPerH(100.0);
  Mekf filter(c);
  // Slow rotation about z_B keeps the Sun (along +z_B at the start, 20° off it later) in the FOV.
  Eigen::Quaterniond q = test::RandomRotation(truth);
  const Eigen::Vector3d w(0.0, 0.0, 0.003);
  const Eigen::Vector3d sun_I = q * Eigen::Vector3d(0.3, 0.1, 1.0).normalized();
  const Eigen::Vector3d field_I = q * Eigen::Vector3d(1.0, -0.5, 0.2).normalized();
  const auto read = [&](double t, VectorObservation& sun, VectorObservation& mag) {
    const FineSunReading s = sun_sensor.Read(t, q.conjugate() * sun_I, 1.0, sun_noise);
    const Eigen::Vector3d B = field_T * (q.conjugate() * field_I);
    const Eigen::Vector3d b(B.x() + mag_noise_T * mag_noise.Gaussian(), B.y() + mag_noise_T * mag_noise.Gaussian(),
                            B.z() + mag_noise_T * mag_noise.Gaussian());
    sun = {s.s_B, sun_I, sc.noise_rad};
    mag = {b, field_I, mag_noise_T / b.norm()};
    return s.valid;
  };
  VectorObservation sun, mag;
  ASSERT_TRUE(read(0.0, sun, mag));
  ASSERT_TRUE(filter.InitialiseFromTriad(sun, mag));
  constexpr int kSteps = 6 * 3600;
  Eigen::Vector3i inside = Eigen::Vector3i::Zero();
  for (int k = 1; k <= kSteps; ++k) {
    q = (q * QuaternionFromRotationVector(w)).normalized();
    ASSERT_TRUE(filter.Propagate(gyro.Sample(k, w, gyro_noise).w_B_rad_s, 1.0));
    ASSERT_TRUE(read(k, sun, mag));
    ASSERT_TRUE(filter.UpdateVector(sun));
    ASSERT_TRUE(filter.UpdateMagnetometer(mag));
    const Eigen::Vector3d e = filter.ErrorAgainst(q, gyro.bias_rad_s()).attitude_B_rad;
    const Eigen::Vector3d bound = filter.Estimate().attitude_3sigma_B_rad;
    for (int a = 0; a < 3; ++a) inside[a] += std::abs(e[a]) <= bound[a];
  }
  for (int a = 0; a < 3; ++a) EXPECT_GE(inside[a], 0.99 * kSteps) << a;
}

}  // namespace
}  // namespace magsim
