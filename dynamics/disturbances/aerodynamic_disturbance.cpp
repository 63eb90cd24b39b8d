#include "dynamics/disturbances/aerodynamic_disturbance.hpp"

#include <utility>

#include "dynamics/disturbances/aerodynamic_torque.hpp"

namespace magsim {

AerodynamicDisturbance::AerodynamicDisturbance(std::vector<Facet> facets, const AtmosphereConfig& atmosphere)
    : facets_(std::move(facets)), atmosphere_(atmosphere) {}

double AerodynamicDisturbance::Density_kg_m3(const DisturbanceInputs& in) const {
  if (in.t_s != cached_t_s_ || in.r_I_m != cached_r_I_m_) {
    cached_density_kg_m3_ = atmosphere_.Density_kg_m3(in.r_I_m, in.r_Sun_I_m);
    cached_t_s_ = in.t_s;
    cached_r_I_m_ = in.r_I_m;
  }
  return cached_density_kg_m3_;
}

Eigen::Vector3d AerodynamicDisturbance::Torque_B_Nm(const DisturbanceInputs& in) const {
  return AerodynamicLoads_B(facets_, MakeAeroFlow(in.r_I_m, in.v_I_m_s, in.R_BI, Density_kg_m3(in))).tau_B_Nm;
}

}  // namespace magsim
