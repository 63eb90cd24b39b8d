#include "magnetometer.hpp"

#include <algorithm>
#include <cmath>

#include "core/attitude.hpp"

namespace magsim {

Magnetometer::Magnetometer(const MagnetometerConfig& c)
    : config_(c),
      ideal_(c.Ideal()),
      R_SB_scale_(R_BO_Nonlinear({c.misalignment_rad[0], c.misalignment_rad[1], c.misalignment_rad[2]}) *
                  Eigen::Vector3d(1.0 + c.scale_factor[0], 1.0 + c.scale_factor[1], 1.0 + c.scale_factor[2]).asDiagonal()),
      bias_T_(c.bias_T[0], c.bias_T[1], c.bias_T[2]),
      C_rod_(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.rod_coupling_T_per_Am2.data())) {}

Eigen::Vector3d Magnetometer::Read(const Eigen::Vector3d& B_true_B_T, const Eigen::Vector3d& m_on_B_Am2,
                                   RandomStream& noise) const {
  if (ideal_) return B_true_B_T;
  Eigen::Vector3d b = R_SB_scale_ * B_true_B_T + bias_T_ + C_rod_ * m_on_B_Am2;
  if (config_.noise_T > 0.0) {
    for (int i = 0; i < 3; ++i) b[i] += config_.noise_T * noise.Gaussian();
  }
  for (int i = 0; i < 3; ++i) {
    if (config_.resolution_T > 0.0) b[i] = std::round(b[i] / config_.resolution_T) * config_.resolution_T;
    b[i] = std::clamp(b[i], -config_.range_T, config_.range_T);
  }
  return b;
}

}  // namespace magsim
