#pragma once
/// The aerodynamic torque on the spacecraft's facets as a disturbance stage: the density of the
/// configured atmosphere (environment/atmosphere.hpp) at the satellite, the flow relative to the
/// co-rotating atmosphere, and Σ r_cp × F over the facets facing it (aerodynamic_torque.hpp):
///   F = −½ ρ |v_rel|² C_D A (n̂·v̂) v̂,   v_rel = v_I − ω⊕ ẑ × r_I.
/// The density and the velocity relative to the air depend only on the orbit and the Sun, which
/// every loop shares at a step: they are computed once per step (the first loop's call), as the
/// flow's direction v̂ and dynamic pressure q = ½ρ|v_rel|², and reused by the others, which only
/// rotate v̂ into their body axes (a rotation keeps |v_rel|) and sum the facets' precomputed terms
/// (aerodynamic_torque.hpp, AerodynamicTorque_B_Nm).
#include <vector>

#include <Eigen/Core>

#include "dynamics/disturbances/aerodynamic_torque.hpp"
#include "dynamics/disturbances/disturbance.hpp"
#include "dynamics/disturbances/surfaces.hpp"
#include "environment/atmosphere.hpp"

namespace magsim {

class AerodynamicDisturbance final : public Disturbance {
 public:
  /// Throws InputError for an invalid atmosphere (AtmosphereConfig::Validate). Harris–Priester reads
  /// DisturbanceInputs::r_Sun_I_m: the builder then turns the Sun on.
  AerodynamicDisturbance(std::vector<Facet> facets, const AtmosphereConfig& atmosphere);
  Eigen::Vector3d Torque_B_Nm(const DisturbanceInputs& in) const override;

 private:
  /// Refreshes the cache when `in` is another step's (time or position differ).
  void Update(const DisturbanceInputs& in) const;

  std::vector<DragFacetTerms> terms_;  ///< the facets', opposite ones paired
  Atmosphere atmosphere_;
  // What the last call's step shares with every loop, keyed by its time and position.
  mutable double cached_t_s_{-1.0};
  mutable Eigen::Vector3d cached_r_I_m_{Eigen::Vector3d::Zero()};
  /// v_rel / |v_rel| with v_rel = v_I − ω⊕ ẑ × r_I; zero when there is no flow (v_rel = 0 or ρ = 0) [-]
  mutable Eigen::Vector3d cached_v_hat_I_{Eigen::Vector3d::Zero()};
  mutable double cached_dynamic_pressure_Pa_{0.0};  ///< ½ ρ |v_rel|² [Pa]
};

}  // namespace magsim
