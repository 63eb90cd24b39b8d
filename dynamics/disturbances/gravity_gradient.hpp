#pragma once
/// Gravity-gradient torque on a rigid body in a point-mass (μ/r²) field, to first order in body size:
///   T_gg_B = 3 μ / r³ · (n̂_B × I · n̂_B)
/// n̂_B = r̂ expressed in body axes (zenith; the nadir −r̂ gives the same torque because the
/// expression is even in n̂). Standard first-order result (e.g. Wie, Space Vehicle Dynamics and Control);
/// the test checks it against a brute-force sum of point-mass torques.
#include <Eigen/Core>

#include "dynamics/disturbances/disturbance.hpp"

namespace magsim {

/// r_B_m = spacecraft position relative to the Earth's centre in body axes (R_BI · r_I) [m].
/// Returns [N·m]. Precondition: r_B_m ≠ 0.
Eigen::Vector3d GravityGradientTorque_B_Nm(const Eigen::Matrix3d& inertia_kgm2, const Eigen::Vector3d& r_B_m);

/// The gravity-gradient torque as a disturbance stage.
class GravityGradientDisturbance final : public Disturbance {
 public:
  explicit GravityGradientDisturbance(const Eigen::Matrix3d& inertia_kgm2) : inertia_kgm2_(inertia_kgm2) {}
  Eigen::Vector3d Torque_B_Nm(const DisturbanceInputs& in) const override {
    return GravityGradientTorque_B_Nm(inertia_kgm2_, in.R_BI * in.r_I_m);
  }

 private:
  Eigen::Matrix3d inertia_kgm2_;  ///< [kg·m²]
};

}  // namespace magsim
