#pragma once
/// The determination error of a loop whose flight software estimates its attitude from vectors
/// (sensors.attitude.estimator: triad | quest | mekf), measured against the truth at every control
/// sample, after the estimator:
///   δθ in B with q_IB,true = q_IB,est ⊗ exp(δθ/2) (estimation/vector_observation.hpp), its angle |δθ|,
///   the rate error ω_est − ω_true in B (the rate the flight software reads minus the true rate),
///   the 3σ bounds 3 √P_ii and NEES = δθᵀ P⁻¹ δθ from the estimator's covariance of δθ (when it has
///   one: TRIAD and QUEST at samples with a solution, the MEKF once initialised).
/// With a consistent estimator NEES is χ² with 3 degrees of freedom; its two-sided 95 % band is
/// [0.2158, 9.3484] (the 2.5 % and 97.5 % quantiles of χ²₃, standard tables, e.g. Bar-Shalom, Li &
/// Kirubarajan 2001, §5.4), and the summary reports the fraction of samples inside it.
/// Sunlit: ν ≥ 0.5 at the sample; eclipse: ν < 0.5 (penumbra counted by its middle).
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/rotation_vector.hpp"

namespace magsim {

inline constexpr double kChi2Dof3Lower95 = 0.215795;   ///< 2.5 % quantile of χ²₃
inline constexpr double kChi2Dof3Upper95 = 9.348404;   ///< 97.5 % quantile of χ²₃

/// RMS and maximum of the angle over a set of samples.
struct AngleStatistics {
  double sum_sq_rad2{0.0};
  double max_rad{0.0};
  long long samples{0};
  void Add(double angle_rad) {
    sum_sq_rad2 += angle_rad * angle_rad;
    max_rad = std::max(max_rad, angle_rad);
    ++samples;
  }
  /// NaN without samples [rad].
  double Rms_rad() const { return samples > 0 ? std::sqrt(sum_sq_rad2 / static_cast<double>(samples)) : std::nan(""); }
  double Max_rad() const { return samples > 0 ? max_rad : std::nan(""); }
};

struct EstimationMetrics {
  AngleStatistics whole, sunlit, eclipse;   ///< |δθ| over the control samples
  AngleStatistics rate;                     ///< |ω_est − ω_true| [rad/s] over the control samples
  long long nees_samples{0};                ///< samples with a covariance
  long long nees_in_band{0};                ///< of those, NEES within the 95 % χ²₃ band
  double nees_sum{0.0};                     ///< Σ NEES over those samples [-]
  double NeesMean() const { return nees_samples > 0 ? nees_sum / static_cast<double>(nees_samples) : std::nan(""); }
  double NeesInBandFraction() const {
    return nees_samples > 0 ? static_cast<double>(nees_in_band) / static_cast<double>(nees_samples) : std::nan("");
  }
};

/// The error of the current sample (held for the log rows until the next control sample).
struct EstimationError {
  Eigen::Vector3d attitude_B_rad{Eigen::Vector3d::Zero()};   ///< δθ [rad]
  double angle_rad{0.0};                                     ///< |δθ| [rad]
  Eigen::Vector3d rate_B_rad_s{Eigen::Vector3d::Zero()};     ///< ω_est − ω_true [rad/s]
  Eigen::Vector3d sigma3_B_rad{Eigen::Vector3d::Constant(std::nan(""))};  ///< 3 √P_ii; NaN without P [rad]
  double nees{std::nan("")};                                 ///< NaN without P [-]
};

class EstimationRecorder {
 public:
  /// One control sample. P_B_rad2: the estimator's covariance or null.
  void Observe(const Eigen::Quaterniond& q_IB_true, const Eigen::Matrix3d& R_BI_est, const Eigen::Vector3d& w_true_B,
               const Eigen::Vector3d& w_est_B, const Eigen::Matrix3d* P_B_rad2, double illuminated_fraction) {
    const Eigen::Quaterniond q_IB_est(R_BI_est.transpose());
    EstimationError& e = error;
    e.attitude_B_rad = RotationVectorFromQuaternion(q_IB_est.conjugate() * q_IB_true);
    e.angle_rad = e.attitude_B_rad.norm();
    e.rate_B_rad_s = w_est_B - w_true_B;
    metrics.whole.Add(e.angle_rad);
    (illuminated_fraction >= 0.5 ? metrics.sunlit : metrics.eclipse).Add(e.angle_rad);
    metrics.rate.Add(e.rate_B_rad_s.norm());
    e.sigma3_B_rad.setConstant(std::nan(""));
    e.nees = std::nan("");
    if (!P_B_rad2) return;
    const Eigen::LLT<Eigen::Matrix3d> llt(*P_B_rad2);
    if (llt.info() != Eigen::Success) return;
    e.sigma3_B_rad = 3.0 * P_B_rad2->diagonal().cwiseSqrt();
    e.nees = e.attitude_B_rad.dot(llt.solve(e.attitude_B_rad));
    ++metrics.nees_samples;
    metrics.nees_sum += e.nees;
    metrics.nees_in_band += (e.nees >= kChi2Dof3Lower95 && e.nees <= kChi2Dof3Upper95);
  }

  EstimationError error;
  EstimationMetrics metrics;
};

}  // namespace magsim
