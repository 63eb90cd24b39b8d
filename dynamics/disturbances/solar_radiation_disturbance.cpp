#include "dynamics/disturbances/solar_radiation_disturbance.hpp"

#include "dynamics/disturbances/srp_torque.hpp"

namespace magsim {

Eigen::Vector3d SolarRadiationDisturbance::Torque_B_Nm(const DisturbanceInputs& in) const {
  if (in.illuminated_fraction <= 0.0) return Eigen::Vector3d::Zero();  // umbra: no light, no Sun direction needed
  if (in.t_s != cached_t_s_ || in.r_I_m != cached_r_I_m_ || in.r_Sun_I_m != cached_r_Sun_I_m_) {
    // MakeSunLight's direction and distance, once per step.
    const SunLight in_I = MakeSunLight(in.r_I_m, in.r_Sun_I_m, Eigen::Matrix3d::Identity(), in.illuminated_fraction);
    cached_s_I_ = in_I.s_B;
    cached_sun_distance_m_ = in_I.sun_distance_m;
    cached_t_s_ = in.t_s;
    cached_r_I_m_ = in.r_I_m;
    cached_r_Sun_I_m_ = in.r_Sun_I_m;
  }
  return SolarRadiationLoads_B(facets_, SunLight{in.R_BI * cached_s_I_, cached_sun_distance_m_, in.illuminated_fraction})
      .tau_B_Nm;
}

}  // namespace magsim
