#include "vector_observation.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace magsim {

bool NormalisedVectors(const VectorObservation& o, Eigen::Vector3d& b_B, Eigen::Vector3d& r_I) {
  const double nb = o.b_B.norm(), nr = o.r_I.norm();
  // The negated comparisons also reject NaN.
  if (!(nb > 0.0) || !(nr > 0.0) || !std::isfinite(nb) || !std::isfinite(nr)) return false;
  if (!(o.sigma_rad > 0.0) || !(o.sigma_rad <= kPi / 2.0)) return false;
  b_B = o.b_B / nb;
  r_I = o.r_I / nr;
  return true;
}

double ResidualChi2(std::span<const VectorObservation> observations, const Eigen::Quaterniond& q_IB) {
  const Eigen::Matrix3d R_BI = q_IB.toRotationMatrix().transpose();
  double chi2 = 0.0;
  for (const VectorObservation& o : observations) {
    const Eigen::Vector3d residual = o.b_B.normalized() - R_BI * o.r_I.normalized();
    chi2 += residual.squaredNorm() / (o.sigma_rad * o.sigma_rad);
  }
  return chi2;
}

}  // namespace magsim
