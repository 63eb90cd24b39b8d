#include "dynamics/disturbances/srp_torque.hpp"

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

}  // namespace magsim
