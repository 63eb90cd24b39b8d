#include "attitude_knowledge.hpp"

#include "core/attitude.hpp"

namespace magsim {

AttitudeEstimate AttitudeKnowledge::Estimate(const Eigen::Vector3d& true_angles_rad, const Eigen::Matrix3d& R_OI,
                                             const Eigen::Matrix3d& R_BI_true, RandomStream& noise) const {
  if (!(noise_rad_ > 0.0)) return {true_angles_rad, R_BI_true};
  Eigen::Vector3d est;
  for (int i = 0; i < 3; ++i) est[i] = true_angles_rad[i] + noise_rad_ * noise.Gaussian();
  return {est, R_BO_Nonlinear({est.x(), est.y(), est.z()}) * R_OI};
}

}  // namespace magsim
