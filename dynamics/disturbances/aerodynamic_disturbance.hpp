#pragma once
/// The aerodynamic torque on the spacecraft's facets as a disturbance stage: the density of the
/// configured atmosphere (environment/atmosphere.hpp) at the satellite, the flow relative to the
/// co-rotating atmosphere, and Σ r_cp × F over the facets facing it (aerodynamic_torque.hpp):
///   F = −½ ρ |v_rel|² C_D A (n̂·v̂) v̂,   v_rel = v_I − ω⊕ ẑ × r_I.
/// The density depends only on the position and the Sun, which every loop shares at a step: it is
/// computed once per step (the first loop's call) and reused by the others.
#include <vector>

#include <Eigen/Core>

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
  double Density_kg_m3(const DisturbanceInputs& in) const;

  std::vector<Facet> facets_;
  Atmosphere atmosphere_;
  // The density of the last call, keyed by its time and position (the same for every loop at a step).
  mutable double cached_t_s_{-1.0};
  mutable Eigen::Vector3d cached_r_I_m_{Eigen::Vector3d::Zero()};
  mutable double cached_density_kg_m3_{0.0};
};

}  // namespace magsim
