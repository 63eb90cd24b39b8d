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

}  // namespace magsim
