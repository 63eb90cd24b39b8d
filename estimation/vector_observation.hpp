#pragma once
/// The signals of attitude determination from vector pairs (Wahba's problem; Markley & Crassidis
/// 2014, ch. 5). One observation is a unit vector measured in body axes b and the same direction known
/// in the reference frame r (the on-board field model's direction, the solar ephemeris): the model is
///   b = R_BI r + noise,  noise ⊥ b with covariance σ² (I − b bᵀ)   (Shuster's QUEST measurement model).
/// I is the frame of the reference vectors (magsim's inertial frame in the loop). The attitude error
/// of every solution is the rotation vector δθ in B with q_IB,true = q_IB,est ⊗ exp(δθ/2)
/// (core/rotation_vector.hpp), i.e. R_BI,true ≈ (I − [δθ×]) R_BI,est, so b_true ≈ b_est + b_est × δθ.
#include <span>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace magsim {

struct VectorObservation {
  Eigen::Vector3d b_B{Eigen::Vector3d::UnitX()};  ///< measured direction in body axes (normalised on use) [-]
  Eigen::Vector3d r_I{Eigen::Vector3d::UnitX()};  ///< reference direction in I (normalised on use) [-]
  double sigma_rad{1e-3};                         ///< 1σ direction error about each axis ⊥ b [rad], in (0, π/2]
};

struct AttitudeSolution {
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};  ///< body → reference frame; identity when invalid
  Eigen::Matrix3d P_B_rad2{Eigen::Matrix3d::Zero()};        ///< covariance of δθ in B [rad²]; zero when invalid
  double residual_chi2{0.0};  ///< Σ |b_i − R_BI r_i|² / σ_i² at the solution [-] (≈ χ² with 2N − 3 dof)
  bool valid{false};          ///< false: degenerate geometry (parallel vectors), a zero vector or σ ≤ 0
};

/// b and r of `observation` normalised into b_B, r_I; false (outputs untouched) for a zero or
/// non-finite vector or a σ outside (0, π/2].
bool NormalisedVectors(const VectorObservation& observation, Eigen::Vector3d& b_B, Eigen::Vector3d& r_I);

/// Σ |b_i − R_BI r_i|² / σ_i² over the observations, all vectors normalised; precondition: every
/// observation passes NormalisedVectors.
double ResidualChi2(std::span<const VectorObservation> observations, const Eigen::Quaterniond& q_IB);

}  // namespace magsim
