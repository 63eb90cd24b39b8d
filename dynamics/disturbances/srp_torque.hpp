#pragma once
/// Solar radiation pressure force and torque on a set of flat facets (surfaces.hpp), each light
/// ray absorbed, specularly reflected or diffusely (Lambert) re-emitted (Montenbruck & Gill,
/// "Satellite Orbits", 2000, §3.4; Wertz, 1978, §17.2):
///   per facet with cos θ = n̂·ŝ > 0 (ŝ: unit vector from the satellite to the Sun, body axes),
///   F = −ν P A cos θ [ (1 − ρ_s) ŝ + 2 (ρ_s cos θ + ρ_d / 3) n̂ ],   τ = r_cp × F,
/// summed over the facets, with ρ_s specular, ρ_d diffuse (absorbed 1 − ρ_s − ρ_d), ν the
/// illuminated fraction of environment/shadow.hpp, and the radiation pressure
///   P = Φ / c · (1 au / d)²,   Φ = 1361 W/m²,
/// d the satellite–Sun distance. Φ is the IAU 2015 Resolution B3 nominal total solar irradiance
/// at 1 au (Kopp & Lean 2011 measured 1360.8 ± 0.5 W/m² at solar minimum; the solar cycle changes
/// it by ~0.1 %), so P(1 au) = 4.54e-6 N/m².
/// Not modelled: the Earth's albedo and infrared emission, thermal re-radiation, facets shadowing
/// each other, and the solar limb darkening in the penumbra.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "dynamics/disturbances/surfaces.hpp"

namespace magsim {

inline constexpr double kSolarIrradianceAt1Au_W_m2 = 1361.0;  ///< Φ, IAU 2015 Resolution B3 [W/m²]

/// The sunlight a surface-force stage needs, one signal per step.
struct SunLight {
  Eigen::Vector3d s_B{1.0, 0.0, 0.0};  ///< unit vector from the satellite to the Sun, body axes [-]
  double sun_distance_m{0.0};          ///< satellite–Sun distance d [m]
  double illuminated_fraction{0.0};    ///< ν ∈ [0, 1] (environment/shadow.hpp) [-]
};

/// P = Φ / c · (1 au / d)² [N/m²]. Precondition: d > 0.
double SolarRadiationPressure_N_m2(double sun_distance_m);

/// SunLight from the satellite and Sun positions in I, the attitude (R_BI) and ν.
SunLight MakeSunLight(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m, const Eigen::Matrix3d& R_BI,
                      double illuminated_fraction);

/// Σ over the sunlit facets. Zero for ν = 0. Never throws, no allocation. Preconditions: |s_B| = 1,
/// d > 0.
SurfaceLoads SolarRadiationLoads_B(std::span<const Facet> facets, const SunLight& light);

/// What the torque alone needs of the facets, worked out once. With c = n̂·ŝ the sum above is
///   τ = −ν P [ (Σ c A (1 − ρ_s) r_cp) × ŝ + Σ (2 A ρ_s c² + (2/3) A ρ_d c) (r_cp × n̂) ]
/// over the sunlit facets (c > 0): one cross product per call instead of two per facet. A facet and
/// one whose normal is exactly opposite (a box's two faces on an axis) share one entry: one n̂·ŝ
/// says which of the two is sunlit (at most one is).
struct SrpFacetSide {
  Eigen::Vector3d absorbed_area_r_cp_B_m3{Eigen::Vector3d::Zero()};  ///< A (1 − ρ_s) r_cp [m³]
  Eigen::Vector3d r_cp_cross_normal_B_m{Eigen::Vector3d::Zero()};    ///< r_cp × n̂ (its own n̂) [m]
  double specular_area_m2{0.0};                                      ///< 2 A ρ_s [m²]
  double diffuse_area_m2{0.0};                                       ///< (2/3) A ρ_d [m²]
};
struct SrpFacetTerms {
  Eigen::Vector3d normal_B{Eigen::Vector3d::UnitZ()};  ///< n̂ of the front facet [-]
  SrpFacetSide front;                                  ///< the facet along +n̂
  SrpFacetSide back;                                   ///< the facet along −n̂ (all zero: none)
};
/// The facets' terms, opposite facets paired (the sum is the same in any grouping).
std::vector<SrpFacetTerms> SrpTermsOf(std::span<const Facet> facets);

/// The torque of SolarRadiationLoads_B from the facets' terms, ŝ_B (unit, body axes) and the
/// pressure times the illuminated fraction ν P [N/m²]. Never throws, no allocation.
Eigen::Vector3d SolarRadiationTorque_B_Nm(std::span<const SrpFacetTerms> terms, const Eigen::Vector3d& s_B,
                                          double illuminated_pressure_N_m2);

}  // namespace magsim
