#include "dynamics/disturbances/solar_radiation_disturbance.hpp"

#include "dynamics/disturbances/srp_torque.hpp"

namespace magsim {

Eigen::Vector3d SolarRadiationDisturbance::Torque_B_Nm(const DisturbanceInputs& in) const {
  if (in.illuminated_fraction <= 0.0) return Eigen::Vector3d::Zero();  // umbra: no light, no Sun direction needed
  return SolarRadiationLoads_B(facets_, MakeSunLight(in.r_I_m, in.r_Sun_I_m, in.R_BI, in.illuminated_fraction)).tau_B_Nm;
}

}  // namespace magsim
