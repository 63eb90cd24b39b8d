#include "dynamics/disturbances/solar_radiation_disturbance.hpp"

namespace magsim {

SolarRadiationDisturbance::SolarRadiationDisturbance(const std::vector<Facet>& facets) : terms_(SrpTermsOf(facets)) {}

Eigen::Vector3d SolarRadiationDisturbance::Torque_B_Nm(const DisturbanceInputs& in) const {
  if (in.illuminated_fraction <= 0.0) return Eigen::Vector3d::Zero();  // umbra: no light, no Sun direction needed
  if (in.sun_distance_m != cached_sun_distance_m_) {  // once per step: the distance changes every step
    cached_pressure_N_m2_ = SolarRadiationPressure_N_m2(in.sun_distance_m);
    cached_sun_distance_m_ = in.sun_distance_m;
  }
  return SolarRadiationTorque_B_Nm(terms_, in.R_BI * in.sun_direction_I, in.illuminated_fraction * cached_pressure_N_m2_);
}

}  // namespace magsim
