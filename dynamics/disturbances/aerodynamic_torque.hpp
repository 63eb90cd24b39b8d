#pragma once
/// Aerodynamic force and torque on a set of flat facets (dynamics/disturbances/surfaces.hpp) in free
/// molecular flow, the usual flat-plate drag model (e.g. Wertz, "Spacecraft Attitude Determination
/// and Control", 1978, §17.2; Vallado, 4th ed., §8.6.2 for the co-rotating atmosphere):
///   v_rel = v_I − ω⊕ × r_I                       (the atmosphere turns with the Earth, ω⊕ = ω⊕ ẑ)
///   per facet with n̂·v̂ > 0 (v̂ = v_rel / |v_rel|, the facets facing the flow):
///   F = −½ ρ |v_rel|² C_D A (n̂·v̂) v̂,   τ = r_cp × F,
/// summed over the facets. Only drag along −v̂ is modelled (no lift, no shear, no thermal
/// re-emission, no wind beyond the rigid co-rotation, no facet shadowing the flow from another).
///
/// Sign: F points against the satellite's motion through the air, and a centre of pressure
/// behind the centre of mass turns the body into the flow (weathervane stability); the test checks
/// both on a single plate.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "dynamics/disturbances/surfaces.hpp"

namespace magsim {

/// The flow a surface-force stage needs, one signal per step.
struct AeroFlow {
  Eigen::Vector3d v_rel_B_m_s{Eigen::Vector3d::Zero()};  ///< velocity of the body relative to the air, body axes [m/s]
  double density_kg_m3{0.0};                             ///< ρ at the satellite [kg/m³]
};

/// v_I − ω⊕ ẑ × r_I (kEarthRotationRate_rad_s, core/constants.hpp) [m/s].
Eigen::Vector3d AtmosphereRelativeVelocity_I_m_s(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s);

/// AeroFlow from the orbit state in I, the attitude (R_BI = v_B from v_I) and the density.
AeroFlow MakeAeroFlow(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s, const Eigen::Matrix3d& R_BI,
                      double density_kg_m3);

/// Σ over the facets facing the flow. Zero for v_rel = 0 or ρ = 0. Never throws, no allocation;
/// finite for finite input.
SurfaceLoads AerodynamicLoads_B(std::span<const Facet> facets, const AeroFlow& flow);

/// What the torque alone needs of the facets, worked out once. Every facet's force is a multiple
/// of −v̂, so Σ r_cp × F = −q (Σ (n̂·v̂) C_D A r_cp) × v̂ over the facets facing the flow
/// (q = ½ρ|v_rel|²). A facet and one whose normal is exactly opposite (a box's two faces on an axis)
/// share one entry: one n̂·v̂ says which of the two faces the flow (at most one does).
struct DragFacetTerms {
  Eigen::Vector3d normal_B{Eigen::Vector3d::UnitZ()};  ///< n̂ of the front facet [-]
  Eigen::Vector3d front_B_m3{Eigen::Vector3d::Zero()};  ///< C_D A r_cp of the facet along +n̂ [m³]
  Eigen::Vector3d back_B_m3{Eigen::Vector3d::Zero()};   ///< C_D A r_cp of the facet along −n̂ (zero: none) [m³]
};
/// The facets' terms, opposite facets paired (the sum is the same in any grouping).
std::vector<DragFacetTerms> DragTermsOf(std::span<const Facet> facets);

/// The torque of AerodynamicLoads_B from the facets' terms, the flow's direction v̂_B (unit, body
/// axes, or zero for no flow) and dynamic pressure q = ½ ρ |v_rel|² [Pa]: the same sum without the
/// force, the speed's square root or a per-facet product that does not depend on the attitude.
/// Never throws, no allocation.
Eigen::Vector3d AerodynamicTorque_B_Nm(std::span<const DragFacetTerms> terms, const Eigen::Vector3d& v_hat_B,
                                       double dynamic_pressure_Pa);

}  // namespace magsim
