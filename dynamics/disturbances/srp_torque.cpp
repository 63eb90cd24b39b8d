#include "dynamics/disturbances/srp_torque.hpp"

#include <cmath>

#include <Eigen/Geometry>  // cross()

#include "core/constants.hpp"

namespace magsim {

double SolarRadiationPressure_N_m2(double sun_distance_m) {
  const double au_over_d = kAstronomicalUnit_m / sun_distance_m;
  return kSolarIrradianceAt1Au_W_m2 / kSpeedOfLight_m_s * au_over_d * au_over_d;
}

SunLight MakeSunLight(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m, const Eigen::Matrix3d& R_BI,
                      double illuminated_fraction) {
  const Eigen::Vector3d to_sun_I_m = r_Sun_I_m - r_sat_I_m;
  const double d_m = to_sun_I_m.norm();
  return {R_BI * (to_sun_I_m / d_m), d_m, illuminated_fraction};
}

SurfaceLoads SolarRadiationLoads_B(std::span<const Facet> facets, const SunLight& light) {
  SurfaceLoads loads;
  if (light.illuminated_fraction <= 0.0) return loads;
  const double pressure_N_m2 = light.illuminated_fraction * SolarRadiationPressure_N_m2(light.sun_distance_m);
  for (const Facet& facet : facets) {
    const double cos_theta = facet.normal_B.dot(light.s_B);
    if (cos_theta <= 0.0) continue;  // the facet faces away from the Sun
    const Eigen::Vector3d F_B_N =
        (-pressure_N_m2 * facet.area_m2 * cos_theta) *
        ((1.0 - facet.specular) * light.s_B + (2.0 * (facet.specular * cos_theta + facet.diffuse / 3.0)) * facet.normal_B);
    loads.F_B_N += F_B_N;
    loads.tau_B_Nm += facet.r_cp_B_m.cross(F_B_N);
  }
  return loads;
}

namespace {

SrpFacetSide SideOf(const Facet& facet) {
  return {(facet.area_m2 * (1.0 - facet.specular)) * facet.r_cp_B_m, facet.r_cp_B_m.cross(facet.normal_B),
          2.0 * facet.area_m2 * facet.specular, (2.0 / 3.0) * facet.area_m2 * facet.diffuse};
}

}  // namespace

std::vector<SrpFacetTerms> SrpTermsOf(std::span<const Facet> facets) {
  std::vector<SrpFacetTerms> terms;
  for (const OppositeFacets& g : PairOppositeFacets(facets)) {
    terms.push_back({facets[g.front].normal_B, SideOf(facets[g.front]),
                     g.back == kNoFacet ? SrpFacetSide{} : SideOf(facets[g.back])});
  }
  return terms;
}

Eigen::Vector3d SolarRadiationTorque_B_Nm(std::span<const SrpFacetTerms> terms, const Eigen::Vector3d& s_B,
                                          double illuminated_pressure_N_m2) {
  Eigen::Vector3d absorbed = Eigen::Vector3d::Zero();   // Σ c A (1 − ρ_s) r_cp [m³]
  Eigen::Vector3d reflected = Eigen::Vector3d::Zero();  // Σ (2 A ρ_s c² + (2/3) A ρ_d c) r_cp × n̂ [m³]
  for (const SrpFacetTerms& t : terms) {
    const double n_dot_s = t.normal_B.dot(s_B);
    // > 0: the front is sunlit; < 0: the back is, with n̂_back·ŝ = −n_dot_s (0: neither, adds 0).
    const SrpFacetSide& side = n_dot_s > 0.0 ? t.front : t.back;
    const double c = std::fabs(n_dot_s);
    absorbed += c * side.absorbed_area_r_cp_B_m3;
    reflected += (c * (side.specular_area_m2 * c + side.diffuse_area_m2)) * side.r_cp_cross_normal_B_m;
  }
  return -illuminated_pressure_N_m2 * (absorbed.cross(s_B) + reflected);
}

}  // namespace magsim
