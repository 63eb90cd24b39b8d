#include "triad.hpp"

#include <array>

namespace magsim {
namespace {

/// The orthonormal triad [t1 t2 t3] of two unit vectors; false when they are too close to parallel.
bool TriadOf(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2, Eigen::Matrix3d& triad) {
  const Eigen::Vector3d cross = v1.cross(v2);
  const double s = cross.norm();
  if (!(s >= kTriadMinSinAngle)) return false;
  const Eigen::Vector3d t2 = cross / s;
  triad.col(0) = v1;
  triad.col(1) = t2;
  triad.col(2) = v1.cross(t2);
  return true;
}

}  // namespace

Eigen::Matrix3d TriadCovariance(const Eigen::Vector3d& b1, double sigma1_rad, const Eigen::Vector3d& b2,
                                double sigma2_rad) {
  const double c = b1.dot(b2);
  const double s2 = b1.cross(b2).squaredNorm();
  const double v1 = sigma1_rad * sigma1_rad, v2 = sigma2_rad * sigma2_rad;
  return v1 * Eigen::Matrix3d::Identity() +
         ((v2 - v1) * b1 * b1.transpose() + v1 * c * (b1 * b2.transpose() + b2 * b1.transpose())) / s2;
}

AttitudeSolution Triad(const VectorObservation& first, const VectorObservation& second) {
  AttitudeSolution solution;
  Eigen::Vector3d b1, r1, b2, r2;
  if (!NormalisedVectors(first, b1, r1) || !NormalisedVectors(second, b2, r2)) return solution;
  Eigen::Matrix3d body, reference;
  if (!TriadOf(b1, b2, body) || !TriadOf(r1, r2, reference)) return solution;
  const Eigen::Matrix3d R_BI = body * reference.transpose();
  // R_BI is orthogonal to round-off (a product of two orthonormal triads), so the quaternion of its
  // transpose is q_IB directly; normalised for the last ulps.
  solution.q_IB = Eigen::Quaterniond(Eigen::Matrix3d(R_BI.transpose())).normalized();
  solution.P_B_rad2 = TriadCovariance(b1, first.sigma_rad, b2, second.sigma_rad);
  const std::array<VectorObservation, 2> pair{first, second};
  solution.residual_chi2 = ResidualChi2(pair, solution.q_IB);
  solution.valid = true;
  return solution;
}

}  // namespace magsim
