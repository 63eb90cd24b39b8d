#include "quest.hpp"

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace magsim {
namespace {

/// Newton–Raphson on the characteristic equation stops when the step is below this (λ ≈ 1 with
/// normalised weights; the next step would be below 1e-24 by the quadratic convergence), when the
/// step stops shrinking (round-off: f is known to ~1e-16, so λ to ~1e-16/f'), or after
/// kQuestMaxIterations. From λ = 1 it takes 2 to 3 steps for noise below 1e-2 rad.
constexpr double kQuestLambdaTolerance = 1e-12;
constexpr int kQuestMaxIterations = 20;

/// Davenport's B and z with normalised weights for the reference vectors turned by diag(flip)
/// (flip = (1, 1, 1): as given). Precondition: every observation passes NormalisedVectors.
void DavenportTerms(std::span<const VectorObservation> observations, const Eigen::Vector3d& flip, Eigen::Matrix3d& B,
                    Eigen::Vector3d& z) {
  double weight_sum = 0.0;
  for (const VectorObservation& o : observations) weight_sum += 1.0 / (o.sigma_rad * o.sigma_rad);
  B.setZero();
  z.setZero();
  for (const VectorObservation& o : observations) {
    const double a = 1.0 / (o.sigma_rad * o.sigma_rad * weight_sum);
    const Eigen::Vector3d b = o.b_B.normalized();
    const Eigen::Vector3d r = flip.cwiseProduct(o.r_I.normalized());
    B += a * b * r.transpose();
    z += a * b.cross(r);
  }
}

/// Σ σ_i⁻² (I − v_i v_iᵀ) of the body (or reference) vectors, and whether it passes the conditioning
/// threshold. The closed-form eigenvalues (computeDirect) have an absolute error of ~1e-16 λ_max,
/// far below the 1e-7 λ_max threshold, and are several times cheaper than the iterative solver.
bool WellConditionedInformation(std::span<const VectorObservation> observations, bool reference,
                                Eigen::Matrix3d& information) {
  information.setZero();
  for (const VectorObservation& o : observations) {
    const Eigen::Vector3d v = (reference ? o.r_I : o.b_B).normalized();
    information += (Eigen::Matrix3d::Identity() - v * v.transpose()) / (o.sigma_rad * o.sigma_rad);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(information, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  return lambda[0] > kQuestMinInformationRatio * lambda[2];
}

/// Checks the observations and the geometry (body AND reference vectors: parallel references leave
/// K's largest eigenvalue double, whatever the body vectors); on success fills the covariance.
bool Prepare(std::span<const VectorObservation> observations, AttitudeSolution& solution) {
  if (observations.size() < 2) return false;
  Eigen::Vector3d b, r;
  for (const VectorObservation& o : observations) {
    if (!NormalisedVectors(o, b, r)) return false;
  }
  Eigen::Matrix3d reference_information;
  if (!WellConditionedInformation(observations, true, reference_information)) return false;
  const QuestCovariance covariance = ShusterCovariance(observations);
  if (!covariance.valid) return false;
  solution.P_B_rad2 = covariance.P_B_rad2;
  return true;
}

/// QUEST in the reference frame I' = diag(flip) I: the unnormalised (x, γ), proportional to q_I'B
/// = (w = γ, x), and f'(λ_max). (x, γ) is the last column of adj(λ_max I − K) = f'(λ_max) q qᵀ, so
/// |(x, γ)| = |f'(λ_max)| |q_4|: that ratio tells how well conditioned the frame is without
/// normalising round-off.
struct QuestFrameSolution {
  Eigen::Vector4d x_gamma;  ///< (x, γ), unnormalised
  double dfdlambda;         ///< f'(λ_max) of the characteristic polynomial
};

QuestFrameSolution QuestInFrame(std::span<const VectorObservation> observations, const Eigen::Vector3d& flip) {
  Eigen::Matrix3d B;
  Eigen::Vector3d z;
  DavenportTerms(observations, flip, B, z);
  const Eigen::Matrix3d S = B + B.transpose();
  const double sigma = B.trace();
  const double kappa = S(0, 0) * S(1, 1) - S(0, 1) * S(0, 1) + S(0, 0) * S(2, 2) - S(0, 2) * S(0, 2) +
                       S(1, 1) * S(2, 2) - S(1, 2) * S(1, 2);  // tr adj S: the principal 2×2 minors
  const double delta = S.determinant();
  const Eigen::Vector3d Sz = S * z;
  const double a = sigma * sigma - kappa;
  const double b = sigma * sigma + z.squaredNorm();
  const double c = delta + z.dot(Sz);
  const double d = Sz.squaredNorm();  // zᵀ S² z, S symmetric
  double lambda = 1.0;                // Σ a_i: λ_max for exact data
  double df = 0.0, previous_step = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kQuestMaxIterations; ++i) {
    const double l2 = lambda * lambda;
    const double f = l2 * l2 - (a + b) * l2 - c * lambda + (a * b + c * sigma - d);
    df = 4.0 * l2 * lambda - 2.0 * (a + b) * lambda - c;
    if (!(std::abs(df) > 0.0)) break;
    const double step = f / df;
    lambda -= step;
    if (std::abs(step) < kQuestLambdaTolerance || std::abs(step) >= previous_step) break;
    previous_step = std::abs(step);
  }
  const double alpha = lambda * lambda - sigma * sigma + kappa;
  const double beta = lambda - sigma;
  const double gamma = (lambda + sigma) * alpha - delta;
  const Eigen::Vector3d x = alpha * z + beta * Sz + S * Sz;
  return {Eigen::Vector4d(x.x(), x.y(), x.z(), gamma), df};
}

}  // namespace

QuestCovariance ShusterCovariance(std::span<const VectorObservation> observations) {
  QuestCovariance result;
  Eigen::Matrix3d information;
  if (!WellConditionedInformation(observations, false, information)) return result;
  // Past the threshold the condition number is < 1e7: the cofactor inverse is accurate to ~1e-9.
  result.P_B_rad2 = information.inverse();
  result.valid = true;
  return result;
}

AttitudeSolution DavenportQ(std::span<const VectorObservation> observations) {
  AttitudeSolution solution;
  if (!Prepare(observations, solution)) return solution;
  Eigen::Matrix3d B;
  Eigen::Vector3d z;
  DavenportTerms(observations, Eigen::Vector3d::Ones(), B, z);
  Eigen::Matrix4d K;
  K.topLeftCorner<3, 3>() = B + B.transpose() - B.trace() * Eigen::Matrix3d::Identity();
  K.topRightCorner<3, 1>() = z;
  K.bottomLeftCorner<1, 3>() = z.transpose();
  K(3, 3) = B.trace();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(K);
  const Eigen::Vector4d q = eigen.eigenvectors().col(3);  // largest eigenvalue last; (q_v, q_4)
  solution.q_IB = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
  solution.residual_chi2 = ResidualChi2(observations, solution.q_IB);
  solution.valid = true;
  return solution;
}

AttitudeSolution Quest(std::span<const VectorObservation> observations) {
  AttitudeSolution solution;
  if (!Prepare(observations, solution)) return solution;
  QuestFrameSolution best = QuestInFrame(observations, Eigen::Vector3d::Ones());
  Eigen::Quaterniond q_turn = Eigen::Quaterniond::Identity();  // q_II' of the frame used
  if (!(best.x_gamma.norm() >= kQuestMinScalar * std::abs(best.dfdlambda))) {
    // Sequential rotations: in the frame I' = R_k(π) I the attitude is q_I'B = q_I'I ⊗ q_IB, whose
    // scalar part is ± the k-th component of q_IB's vector, so one of the three frames has
    // |q_4'| ≥ |q_v|/√3 ≈ 0.58. The largest |(x, γ)| (= |f'| |q_4'|, f' the same in every frame)
    // picks it; turn back with q_IB = q_II' ⊗ q_I'B, q_II' = (0, e_k), the same half turn.
    const std::array<Eigen::Vector3d, 3> flips{Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(-1, 1, -1),
                                               Eigen::Vector3d(-1, -1, 1)};
    best.x_gamma.setZero();
    for (int k = 0; k < 3; ++k) {
      const QuestFrameSolution turned = QuestInFrame(observations, flips[static_cast<std::size_t>(k)]);
      if (turned.x_gamma.norm() > best.x_gamma.norm()) {
        best = turned;
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k);
        q_turn = Eigen::Quaterniond(0.0, axis.x(), axis.y(), axis.z());
      }
    }
  }
  const Eigen::Vector4d& xg = best.x_gamma;
  // Never reached with the geometry checked above (λ_max is then simple, so one frame has
  // |(x, γ)| ≥ 0.58 |f'| > 0); kept so that no input can make a NaN.
  if (!(xg.norm() > 0.0) || !xg.allFinite()) return AttitudeSolution{};
  const Eigen::Quaterniond q_IB = q_turn * Eigen::Quaterniond(xg[3], xg[0], xg[1], xg[2]).normalized();
  solution.q_IB = q_IB.normalized();
  solution.residual_chi2 = ResidualChi2(observations, solution.q_IB);
  solution.valid = true;
  return solution;
}

}  // namespace magsim
