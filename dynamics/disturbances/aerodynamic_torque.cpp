#include "dynamics/disturbances/aerodynamic_torque.hpp"

#include <Eigen/Geometry>  // cross()

#include "core/constants.hpp"

namespace magsim {

Eigen::Vector3d AtmosphereRelativeVelocity_I_m_s(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s) {
  // ω⊕ ẑ × r = ω⊕ (−r_y, r_x, 0).
  return v_I_m_s - kEarthRotationRate_rad_s * Eigen::Vector3d(-r_I_m.y(), r_I_m.x(), 0.0);
}

AeroFlow MakeAeroFlow(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s, const Eigen::Matrix3d& R_BI,
                      double density_kg_m3) {
  return {R_BI * AtmosphereRelativeVelocity_I_m_s(r_I_m, v_I_m_s), density_kg_m3};
}

SurfaceLoads AerodynamicLoads_B(std::span<const Facet> facets, const AeroFlow& flow) {
  SurfaceLoads loads;
  const double speed_m_s = flow.v_rel_B_m_s.norm();
  if (speed_m_s == 0.0 || flow.density_kg_m3 == 0.0) return loads;
  const Eigen::Vector3d v_hat = flow.v_rel_B_m_s / speed_m_s;
  // Every facet's force is a multiple f_i of −v̂, so Σ r_i × F_i = −(Σ f_i r_i) × v̂: one cross
  // product for the whole surface instead of one per facet.
  double f_sum = 0.0;
  Eigen::Vector3d f_weighted_r_cp = Eigen::Vector3d::Zero();
  for (const Facet& facet : facets) {
    const double cos_incidence = facet.normal_B.dot(v_hat);
    if (cos_incidence <= 0.0) continue;  // in the facet's own wake
    const double f = facet.drag_coefficient * facet.area_m2 * cos_incidence;
    f_sum += f;
    f_weighted_r_cp += f * facet.r_cp_B_m;
  }
  const double dynamic_pressure_Pa = 0.5 * flow.density_kg_m3 * speed_m_s * speed_m_s;
  loads.F_B_N = (-dynamic_pressure_Pa * f_sum) * v_hat;
  loads.tau_B_Nm = (-dynamic_pressure_Pa * f_weighted_r_cp).cross(v_hat);
  return loads;
}

std::vector<DragFacetTerms> DragTermsOf(std::span<const Facet> facets) {
  const auto term = [&](std::size_t i) -> Eigen::Vector3d {
    if (i == kNoFacet) return Eigen::Vector3d::Zero();
    return (facets[i].drag_coefficient * facets[i].area_m2) * facets[i].r_cp_B_m;
  };
  std::vector<DragFacetTerms> terms;
  for (const OppositeFacets& g : PairOppositeFacets(facets)) terms.push_back({facets[g.front].normal_B, term(g.front), term(g.back)});
  return terms;
}

Eigen::Vector3d AerodynamicTorque_B_Nm(std::span<const DragFacetTerms> terms, const Eigen::Vector3d& v_hat_B,
                                       double dynamic_pressure_Pa) {
  Eigen::Vector3d weighted_r_cp = Eigen::Vector3d::Zero();  // Σ (n̂·v̂) C_D A r_cp over the facets facing the flow [m³]
  for (const DragFacetTerms& t : terms) {
    const double c = t.normal_B.dot(v_hat_B);
    // c > 0: the front faces the flow; c < 0: the back does, with n̂_back·v̂ = −c (c = 0: neither).
    if (c > 0.0) {
      weighted_r_cp += c * t.front_B_m3;
    } else {
      weighted_r_cp -= c * t.back_B_m3;
    }
  }
  return (-dynamic_pressure_Pa * weighted_r_cp).cross(v_hat_B);
}

}  // namespace magsim
