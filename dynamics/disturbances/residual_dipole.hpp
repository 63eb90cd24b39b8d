#pragma once
/// A body-fixed residual magnetic dipole m_res (uncompensated currents and magnetised parts): the
/// torque m_res × B_true_B, the same law as the rods' (paper Eq. 2), always on.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "dynamics/disturbances/disturbance.hpp"

namespace magsim {

class ResidualDipoleTorque final : public Disturbance {
 public:
  explicit ResidualDipoleTorque(const Eigen::Vector3d& m_res_B_Am2) : m_res_B_Am2_(m_res_B_Am2) {}
  Eigen::Vector3d Torque_B_Nm(const DisturbanceInputs& in) const override { return m_res_B_Am2_.cross(in.B_true_B_T); }

 private:
  Eigen::Vector3d m_res_B_Am2_;  ///< [A·m²]
};

}  // namespace magsim
