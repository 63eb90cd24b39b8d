#include "dynamics/disturbances/aerodynamic_disturbance.hpp"

#include <utility>

#include "dynamics/disturbances/aerodynamic_torque.hpp"

namespace magsim {

AerodynamicDisturbance::AerodynamicDisturbance(std::vector<Facet> facets, const AtmosphereConfig& atmosphere)
    : facets_(std::move(facets)), atmosphere_(atmosphere) {}

void AerodynamicDisturbance::Update(const DisturbanceInputs& in) const {
  if (in.t_s == cached_t_s_ && in.r_I_m == cached_r_I_m_) return;
  cached_density_kg_m3_ = atmosphere_.Density_kg_m3(in.r_I_m, in.r_Sun_I_m);
  cached_v_rel_I_m_s_ = AtmosphereRelativeVelocity_I_m_s(in.r_I_m, in.v_I_m_s);
  cached_t_s_ = in.t_s;
  cached_r_I_m_ = in.r_I_m;
}

Eigen::Vector3d AerodynamicDisturbance::Torque_B_Nm(const DisturbanceInputs& in) const {
  Update(in);
  // MakeAeroFlow's R_BI · v_rel with v_rel from the step's cache.
  return AerodynamicLoads_B(facets_, AeroFlow{in.R_BI * cached_v_rel_I_m_s_, cached_density_kg_m3_}).tau_B_Nm;
}

}  // namespace magsim
