#include "mekf.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "core/constants.hpp"
#include "core/range_check.hpp"
#include "core/rotation_vector.hpp"
#include "core/skew.hpp"
#include "estimation/triad.hpp"

namespace magsim {
namespace {

/// Below this |ω̂| Δt [rad] Φ's coefficients come from their Taylor series: the first neglected terms
/// are x⁶/5040 and smaller relative at x = 1e-2, while the closed forms lose ~1e-11 there to the
/// cancellation in x − sin x.
constexpr double kPhiSeriesAngle_rad = 1e-2;
constexpr double kMaxPropagationStep_s = 100.0;

}  // namespace

void MekfConfig::Validate() const {
  CheckRange(gyro_arw_rad_per_sqrt_s, 0.0, 0.05, "gyro_arw_rad_per_sqrt_s", "rad/sqrt(s)");
  CheckRange(gyro_rrw_rad_per_s_1p5, 0.0, 0.1, "gyro_rrw_rad_per_s_1p5", "rad/s^1.5");
  CheckRange(initial_bias_sigma_rad_s, 0.0, 0.2, "initial_bias_sigma_rad_s", "rad/s", LowerBound::kOpen);
  CheckRange(magnetometer_model_error_sigma_rad, 0.0, kPi / 2.0, "magnetometer_model_error_sigma_rad", "rad");
}

Mekf::Mekf(const MekfConfig& config) : config_(config) {}

void Mekf::Initialise(const Eigen::Quaterniond& q_IB, const Eigen::Vector3d& bias_rad_s, const Matrix6d& P) {
  q_IB_ = q_IB.normalized();
  bias_rad_s_ = bias_rad_s;
  P_ = P;
  w_est_B_rad_s_.setZero();
  w_meas_B_rad_s_.setZero();
  initialised_ = true;
  Condition();
}

bool Mekf::InitialiseFromTriad(const VectorObservation& first, const VectorObservation& second) {
  const AttitudeSolution triad = Triad(first, second);
  if (!triad.valid) return false;
  Matrix6d P = Matrix6d::Zero();
  P.topLeftCorner<3, 3>() = triad.P_B_rad2;
  P.bottomRightCorner<3, 3>() =
      config_.initial_bias_sigma_rad_s * config_.initial_bias_sigma_rad_s * Eigen::Matrix3d::Identity();
  Initialise(triad.q_IB, Eigen::Vector3d::Zero(), P);
  return true;
}

bool Mekf::Propagate(const Eigen::Vector3d& w_meas_B_rad_s, double dt_s) {
  if (!initialised_ || !(dt_s > 0.0) || !(dt_s <= kMaxPropagationStep_s) || !w_meas_B_rad_s.allFinite()) return false;
  w_meas_B_rad_s_ = w_meas_B_rad_s;
  const Eigen::Vector3d w = w_meas_B_rad_s - bias_rad_s_;
  w_est_B_rad_s_ = w;
  q_IB_ = (q_IB_ * QuaternionFromRotationVector(w * dt_s)).normalized();

  // Φ's three coefficients c1 = sin x/|ω|, c2 = (1 − cos x)/|ω|², c3 = (x − sin x)/|ω|³.
  const double w_norm = w.norm();
  const double x = w_norm * dt_s;
  double c1, c2, c3;
  if (x < kPhiSeriesAngle_rad) {
    const double x2 = x * x, x4 = x2 * x2;
    c1 = dt_s * (1.0 - x2 / 6.0 + x4 / 120.0);
    c2 = dt_s * dt_s * (0.5 - x2 / 24.0 + x4 / 720.0);
    c3 = dt_s * dt_s * dt_s * (1.0 / 6.0 - x2 / 120.0 + x4 / 5040.0);
  } else {
    c1 = std::sin(x) / w_norm;
    c2 = (1.0 - std::cos(x)) / (w_norm * w_norm);
    c3 = (x - std::sin(x)) / (w_norm * w_norm * w_norm);
  }
  const Eigen::Matrix3d W = Skew(w);
  const Eigen::Matrix3d W2 = W * W;
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Phi11 = I3 - c1 * W + c2 * W2;
  const Eigen::Matrix3d Phi12 = -dt_s * I3 + c2 * W - c3 * W2;

  // Φ P Φᵀ by blocks (Φ21 = 0, Φ22 = I), P = [[Pa, Pc], [Pcᵀ, Pb]]: with T = Φ11 Pc + Φ12 Pb,
  //   top-left Φ11 Pa Φ11ᵀ + Φ11 Pc Φ12ᵀ + Φ12 Pcᵀ Φ11ᵀ + Φ12 Pb Φ12ᵀ = (Φ11 Pa + Φ12 Pcᵀ) Φ11ᵀ + T Φ12ᵀ,
  //   top-right T, bottom-right Pb: six 3×3 products instead of two 6×6 ones.
  const Eigen::Matrix3d Pa = P_.topLeftCorner<3, 3>(), Pc = P_.topRightCorner<3, 3>(), Pb = P_.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d T = Phi11 * Pc + Phi12 * Pb;
  const double sv2 = config_.gyro_arw_rad_per_sqrt_s * config_.gyro_arw_rad_per_sqrt_s;
  const double su2 = config_.gyro_rrw_rad_per_s_1p5 * config_.gyro_rrw_rad_per_s_1p5;
  const double q_attitude = sv2 * dt_s + su2 * dt_s * dt_s * dt_s / 3.0;  // Q's three scalar blocks
  const double q_cross = -su2 * dt_s * dt_s / 2.0;
  const double q_bias = su2 * dt_s;
  P_.topLeftCorner<3, 3>() = (Phi11 * Pa + Phi12 * Pc.transpose()) * Phi11.transpose() + T * Phi12.transpose() + q_attitude * I3;
  P_.topRightCorner<3, 3>() = T + q_cross * I3;
  P_.bottomLeftCorner<3, 3>() = P_.topRightCorner<3, 3>().transpose();
  P_.bottomRightCorner<3, 3>() = Pb + q_bias * I3;
  Condition();
  return true;
}

bool Mekf::UpdateVector(const VectorObservation& observation) {
  Eigen::Vector3d b_meas, r;
  if (!initialised_ || !NormalisedVectors(observation, b_meas, r)) return false;
  const double R = observation.sigma_rad * observation.sigma_rad;
  const Eigen::Vector3d b_est = q_IB_.conjugate() * r;  // R̂_BI r
  // Two unit vectors ⊥ b̂ (from the coordinate axis least aligned with b̂): E = [e1 e2].
  Eigen::Index least;
  b_est.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d e1 = b_est.cross(Eigen::Vector3d::Unit(least)).normalized();
  const Eigen::Vector3d e2 = b_est.cross(e1);
  Eigen::Matrix<double, 2, 3> Et;
  Et.row(0) = e1.transpose();
  Et.row(1) = e2.transpose();
  const Eigen::Matrix<double, 2, 3> H = Et * Skew(b_est);  // the attitude block; the bias block is 0
  const Eigen::Matrix<double, 6, 2> PHt = P_.leftCols<3>() * H.transpose();
  const Eigen::Matrix2d S = H * PHt.topRows<3>() + R * Eigen::Matrix2d::Identity();
  const double det = S.determinant();
  if (!(det > 0.0)) return false;  // S ≥ σ² I: only reachable with a broken P
  const Eigen::Matrix2d S_inv = (Eigen::Matrix2d() << S(1, 1), -S(0, 1), -S(1, 0), S(0, 0)).finished() / det;
  const Eigen::Matrix<double, 6, 2> K = PHt * S_inv;
  // Joseph form by blocks: K H_full = [M 0] with M = K H, so (I − K H) P = P − M P_top (P_top the
  // first three rows) and Y (I − K H)ᵀ = Y − Y_left Mᵀ: 6×3 by 3×6 products instead of 6×6 ones.
  const Eigen::Matrix<double, 6, 3> M = K * H;
  const Matrix6d Y = P_ - M * P_.topRows<3>();
  P_ = Y - Y.leftCols<3>() * M.transpose() + R * K * K.transpose();
  const Vector6d dx = K * (Et * (b_meas - b_est));
  q_IB_ = (q_IB_ * QuaternionFromRotationVector(dx.head<3>())).normalized();
  bias_rad_s_ += dx.tail<3>();
  w_est_B_rad_s_ = w_meas_B_rad_s_ - bias_rad_s_;
  Condition();
  return true;
}

bool Mekf::UpdateMagnetometer(const VectorObservation& observation) {
  // The sensor's own σ must be valid; the inflated one is checked against (0, π/2] by UpdateVector.
  if (!(observation.sigma_rad > 0.0)) return false;
  VectorObservation inflated = observation;
  inflated.sigma_rad = std::hypot(observation.sigma_rad, config_.magnetometer_model_error_sigma_rad);
  return UpdateVector(inflated);
}

void Mekf::Condition() {
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) P_(i, j) = P_(j, i) = 0.5 * (P_(i, j) + P_(j, i));
  }
  // A sum is finite exactly when every term is (magnitudes here are far below overflow).
  const bool finite = std::isfinite(P_.sum() + bias_rad_s_.sum() + q_IB_.coeffs().sum());
  if (!finite) {
    initialised_ = false;
    q_IB_ = Eigen::Quaterniond::Identity();
    bias_rad_s_.setZero();
    P_.setZero();
  }
}

MekfEstimate Mekf::Estimate() const {
  MekfEstimate e;
  if (!initialised_) return e;
  e.q_IB = q_IB_;
  e.bias_rad_s = bias_rad_s_;
  e.w_BI_B_rad_s = w_est_B_rad_s_;
  const Vector6d sigma = P_.diagonal().cwiseMax(0.0).cwiseSqrt();
  e.attitude_3sigma_B_rad = 3.0 * sigma.head<3>();
  e.bias_3sigma_rad_s = 3.0 * sigma.tail<3>();
  e.valid = true;
  return e;
}

MekfError Mekf::ErrorAgainst(const Eigen::Quaterniond& q_IB_true, const Eigen::Vector3d& bias_true_rad_s) const {
  MekfError e;
  if (!initialised_) return e;
  e.attitude_B_rad = RotationVectorFromQuaternion(q_IB_.conjugate() * q_IB_true);
  e.angle_rad = e.attitude_B_rad.norm();
  e.bias_rad_s = bias_true_rad_s - bias_rad_s_;
  Vector6d x;
  x << e.attitude_B_rad, e.bias_rad_s;
  const Eigen::LLT<Matrix6d> full(P_);
  const Eigen::LLT<Eigen::Matrix3d> attitude(P_.topLeftCorner<3, 3>());
  if (full.info() != Eigen::Success || attitude.info() != Eigen::Success) return e;
  e.nees = x.dot(full.solve(x));
  e.nees_attitude = e.attitude_B_rad.dot(attitude.solve(e.attitude_B_rad));
  e.valid = true;
  return e;
}

}  // namespace magsim
