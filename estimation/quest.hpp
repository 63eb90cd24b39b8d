#pragma once
/// Optimal attitude from N ≥ 2 weighted vector observations (Wahba's problem): maximise
///   g(R_BI) = Σ a_i b_iᵀ R_BI r_i,  a_i = σ_i⁻² / Σ_j σ_j⁻²,
/// written with Davenport's matrix (Keat 1977; Shuster & Oh 1981):
///   B = Σ a_i b_i r_iᵀ,  S = B + Bᵀ,  σ = tr B,  z = Σ a_i b_i × r_i,
///   K = [[S − σ I, z], [zᵀ, σ]],  g = qᵀ K q  for q = (q_v, q_4) with R_BI = (q_4² − |q_v|²) I + 2 q_v q_vᵀ − 2 q_4 [q_v×];
/// in magsim's convention that q is q_IB = (w = q_4, x, y, z = q_v) (core/quaternion.hpp).
///  * DavenportQ: the eigenvector of K's largest eigenvalue (Eigen's fixed-size symmetric solver).
///  * Quest: λ_max by Newton–Raphson on K's characteristic equation from λ = 1 (Shuster & Oh 1981):
///      λ⁴ − (a + b) λ² − c λ + (a b + c σ − d) = 0,  a = σ² − κ, b = σ² + zᵀz, c = Δ + zᵀ S z, d = zᵀ S² z,
///      κ = tr adj S, Δ = det S;
///    then q ∝ (x, γ) with α = λ² − σ² + κ, β = λ − σ, γ = (λ + σ) α − Δ, x = (α I + β S + S²) z.
///    (x, γ) vanishes at a 180° rotation; when |q_4| < kQuestMinScalar, Shuster & Oh's method of
///    sequential rotations solves again with the reference frame turned 180° about x, y and z and
///    keeps the best conditioned one, turned back.
/// Both return the covariance of δθ in B (Shuster's form, first order in the noise)
///   P = (Σ σ_i⁻² (I − b_i b_iᵀ))⁻¹
/// and are invalid (identity, never NaN) when the body or the reference vectors do not determine the
/// attitude (λ_min / λ_max of that information matrix, or of the same built from the r_i, below
/// kQuestMinInformationRatio: two equal-weight vectors closer than ≈ 0.036°), for a zero vector, a σ
/// outside (0, π/2] or fewer than 2 observations.
/// Measured (tests/estimation/quest_test.cpp): exact vectors give the rotation back within 1.4e-13 rad
/// (q-method 3.7e-14) over 2000 random triples, 180° rotations within 1e-12; Quest agrees with
/// DavenportQ within 1e-10 rad on 2000 noisy cases (σ 1–10 mrad, vectors ≥ 10° apart). Both lose
/// digits like round-off / (gap between K's two largest eigenvalues), which is small exactly when the
/// attitude is poorly determined about one axis; measured in the solution's own σ (whitened by P)
/// the two differ by < 1e-6 σ even with weights 1e4 apart.
/// Never throws; no allocation.
#include <span>

#include "estimation/vector_observation.hpp"

namespace magsim {

/// |q_4| below which Quest turns the reference frame (q_4 = cos(θ/2): rotations beyond ≈ 145°).
inline constexpr double kQuestMinScalar = 0.3;
inline constexpr double kQuestMinInformationRatio = 1e-7;

AttitudeSolution DavenportQ(std::span<const VectorObservation> observations);
AttitudeSolution Quest(std::span<const VectorObservation> observations);

/// Shuster's covariance above for the body vectors of `observations`; `valid` false when singular.
/// Also the check both solvers use for a determined attitude.
struct QuestCovariance {
  Eigen::Matrix3d P_B_rad2{Eigen::Matrix3d::Zero()};  ///< [rad²]
  bool valid{false};
};
QuestCovariance ShusterCovariance(std::span<const VectorObservation> observations);

}  // namespace magsim
