#include "sun_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/attitude.hpp"
#include "core/range_check.hpp"

namespace magsim {
namespace {

void CheckSunlitThresholdAndPeriod(double min_illuminated_fraction, double sample_period_s) {
  CheckRange(min_illuminated_fraction, 0.0, 1.0, "min_illuminated_fraction", "", LowerBound::kOpen);
  CheckRange(sample_period_s, 1e-3, 100.0, "sample_period_s", "s");
}

}  // namespace

void CoarseSunSensorConfig::Validate() const {
  const std::size_t n = head_normals_B.size();
  CheckRule(n >= 3 && n <= static_cast<std::size_t>(kMaxCoarseSunHeads), "head_normals_B",
            "must list 3 to " + std::to_string(kMaxCoarseSunHeads) + " heads, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double norm = head_normals_B[i].norm();
    // 1e-6: a normal typed with six digits is at least that long; zero or NaN is an error.
    CheckRule(std::isfinite(norm) && norm > 1e-6, "head_normals_B[" + std::to_string(i) + "]",
              "must be a finite non-zero vector");
  }
  CheckRange(fov_half_angle_rad, 0.0, kPi / 2.0, "fov_half_angle_rad", "rad", LowerBound::kOpen);
  CheckRange(noise, 0.0, 0.5, "noise", "(fraction of full scale)");
  CheckRange(bias, -0.5, 0.5, "bias", "(fraction of full scale)");
  CheckRange(detection_threshold, 0.0, 0.9, "detection_threshold", "(fraction of full scale)");
  CheckSunlitThresholdAndPeriod(min_illuminated_fraction, sample_period_s);
}

CoarseSunSensor::CoarseSunSensor(const CoarseSunSensorConfig& c)
    : head_count_(static_cast<int>(c.head_normals_B.size())), cos_fov_(std::cos(c.fov_half_angle_rad)), config_(c) {
  for (int i = 0; i < head_count_; ++i) normals_B_[static_cast<std::size_t>(i)] = c.head_normals_B[static_cast<std::size_t>(i)].normalized();
}

CoarseSunReading CoarseSunSensor::Read(double t_s, const Eigen::Vector3d& s_true_B, double nu, RandomStream& noise) const {
  CoarseSunReading r;
  r.t_s = t_s;
  r.head_count = head_count_;
  const double s_norm = s_true_B.norm();
  const Eigen::Vector3d s = s_norm > 0.0 ? Eigen::Vector3d(s_true_B / s_norm) : Eigen::Vector3d::Zero();
  Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();  // Σ n nᵀ over the used heads
  Eigen::Vector3d weighted_sum = Eigen::Vector3d::Zero();   // Σ n c
  for (int i = 0; i < head_count_; ++i) {
    const Eigen::Vector3d& n = normals_B_[static_cast<std::size_t>(i)];
    const double cos_theta = n.dot(s);
    // Cone FOV: cos θ ≥ cos FOV, and always on the front side (cos θ > 0) even for FOV = 90°.
    double c = cos_theta > 0.0 && cos_theta >= cos_fov_ ? nu * cos_theta : 0.0;
    c += config_.bias;
    if (config_.noise > 0.0) c += config_.noise * noise.Gaussian();
    c = std::max(c, 0.0);
    r.head_output[static_cast<std::size_t>(i)] = c;
    if (c >= config_.detection_threshold && c > 0.0) {
      normal_matrix += n * n.transpose();
      weighted_sum += c * n;
      ++r.heads_used;
    }
  }
  if (!(nu >= config_.min_illuminated_fraction) || r.heads_used < 3) return r;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(normal_matrix, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  if (!(lambda[0] >= kCoarseSunMinEigenvalueRatio * lambda[2])) return r;
  const Eigen::Vector3d s_hat = normal_matrix.ldlt().solve(weighted_sum);
  const double norm = s_hat.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return r;
  r.s_B = s_hat / norm;
  r.valid = true;
  return r;
}

void FineSunSensorConfig::Validate() const {
  const char* const axes[3] = {"[0]", "[1]", "[2]"};
  for (std::size_t i = 0; i < 3; ++i) CheckRange(mounting_rad[i], -kPi, kPi, std::string("mounting_rad") + axes[i], "rad");
  CheckRange(fov_half_angle_rad, 0.0, 80.0 * kDegToRad, "fov_half_angle_rad", "rad", LowerBound::kOpen);
  CheckRange(noise_rad, 0.0, 0.01, "noise_rad", "rad");
  for (std::size_t i = 0; i < 2; ++i) CheckRange(bias_rad[i], -0.01, 0.01, std::string("bias_rad") + axes[i], "rad");
  CheckRange(resolution_rad, 0.0, 0.01, "resolution_rad", "rad");
  CheckSunlitThresholdAndPeriod(min_illuminated_fraction, sample_period_s);
}

FineSunSensor::FineSunSensor(const FineSunSensorConfig& c)
    : R_SB_(R_BO_Nonlinear({c.mounting_rad[0], c.mounting_rad[1], c.mounting_rad[2]})),
      tan_fov_(std::tan(c.fov_half_angle_rad)),
      config_(c) {}

FineSunReading FineSunSensor::Read(double t_s, const Eigen::Vector3d& s_true_B, double nu, RandomStream& noise) const {
  FineSunReading r;
  r.t_s = t_s;
  const Eigen::Vector3d s_S = R_SB_ * s_true_B;
  // Draw first, whatever the geometry, so the noise stream does not depend on it.
  double noise_alpha = 0.0, noise_beta = 0.0;
  if (config_.noise_rad > 0.0) {
    noise_alpha = config_.noise_rad * noise.Gaussian();
    noise_beta = config_.noise_rad * noise.Gaussian();
  }
  const bool in_fov = s_S.z() > 0.0 && std::abs(s_S.x()) <= tan_fov_ * s_S.z() && std::abs(s_S.y()) <= tan_fov_ * s_S.z();
  if (!in_fov || !(nu >= config_.min_illuminated_fraction)) return r;
  double alpha = std::atan2(s_S.x(), s_S.z()) + config_.bias_rad[0] + noise_alpha;
  double beta = std::atan2(s_S.y(), s_S.z()) + config_.bias_rad[1] + noise_beta;
  if (config_.resolution_rad > 0.0) {
    alpha = std::round(alpha / config_.resolution_rad) * config_.resolution_rad;
    beta = std::round(beta / config_.resolution_rad) * config_.resolution_rad;
  }
  // Within the documented ranges |α|, |β| < 80° + 0.57° + 5σ·0.57°, far from 90° where the
  // reconstruction below would flip or vanish; the check keeps any input from producing it.
  const double ca = std::cos(alpha), cb = std::cos(beta);
  if (!(ca > 0.0 && cb > 0.0)) return r;
  const Eigen::Vector3d m_S(std::sin(alpha) * cb, ca * std::sin(beta), ca * cb);
  r.alpha_rad = alpha;
  r.beta_rad = beta;
  r.s_B = R_SB_.transpose() * m_S.normalized();
  r.valid = true;
  return r;
}

}  // namespace magsim
