#include "dynamics/disturbances/aerodynamic_disturbance.hpp"

#include <cmath>

namespace magsim {

AerodynamicDisturbance::AerodynamicDisturbance(std::vector<Facet> facets, const AtmosphereConfig& atmosphere)
    : terms_(DragTermsOf(facets)), atmosphere_(atmosphere) {}

void AerodynamicDisturbance::Update(const DisturbanceInputs& in) const {
  if (in.t_s == cached_t_s_ && in.r_I_m == cached_r_I_m_) return;
  const double density_kg_m3 = atmosphere_.Density_kg_m3(in.r_I_m, in.r_Sun_I_m);
  const Eigen::Vector3d v_rel_I_m_s = AtmosphereRelativeVelocity_I_m_s(in.r_I_m, in.v_I_m_s);
  const double speed_m_s = v_rel_I_m_s.norm();
  if (speed_m_s > 0.0 && density_kg_m3 > 0.0) {
    cached_v_hat_I_ = v_rel_I_m_s / speed_m_s;
    cached_dynamic_pressure_Pa_ = 0.5 * density_kg_m3 * speed_m_s * speed_m_s;
  } else {  // no flow: no facet faces it, the torque is zero
    cached_v_hat_I_.setZero();
    cached_dynamic_pressure_Pa_ = 0.0;
  }
  cached_t_s_ = in.t_s;
  cached_r_I_m_ = in.r_I_m;
}

Eigen::Vector3d AerodynamicDisturbance::Torque_B_Nm(const DisturbanceInputs& in) const {
  Update(in);
  return AerodynamicTorque_B_Nm(terms_, in.R_BI * cached_v_hat_I_, cached_dynamic_pressure_Pa_);
}

}  // namespace magsim
