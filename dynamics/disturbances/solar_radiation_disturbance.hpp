#pragma once
/// The solar radiation pressure torque on the spacecraft's facets as a disturbance stage: per sunlit
/// facet the absorbed, specular and diffuse parts of srp_torque.hpp,
///   F = −ν P A cos θ [ (1 − ρ_s) ŝ + 2 (ρ_s cos θ + ρ_d / 3) n̂ ],   τ = r_cp × F,
/// with P from the Sun's actual distance and ν the illuminated fraction of the step's environment
/// (environment/shadow.hpp). Zero, and nothing computed, in the umbra (ν = 0). The direction to the
/// Sun in I and its distance are the environment's (DisturbanceInputs, shared with the sun sensor),
/// the pressure is computed once per step (the first loop's call); each loop only rotates ŝ into
/// its body axes and sums the facets' precomputed terms (srp_torque.hpp, SolarRadiationTorque_B_Nm).
#include <vector>

#include <Eigen/Core>

#include "dynamics/disturbances/disturbance.hpp"
#include "dynamics/disturbances/srp_torque.hpp"
#include "dynamics/disturbances/surfaces.hpp"

namespace magsim {

class SolarRadiationDisturbance final : public Disturbance {
 public:
  /// Reads DisturbanceInputs::sun_direction_I, sun_distance_m and illuminated_fraction: the builder
  /// turns the Sun on.
  explicit SolarRadiationDisturbance(const std::vector<Facet>& facets);
  Eigen::Vector3d Torque_B_Nm(const DisturbanceInputs& in) const override;

 private:
  std::vector<SrpFacetTerms> terms_;  ///< the facets', opposite ones paired
  // The pressure of the last call's step, keyed by its satellite–Sun distance.
  mutable double cached_sun_distance_m_{-1.0};  ///< [m]
  mutable double cached_pressure_N_m2_{0.0};    ///< P at that distance [N/m²]
};

}  // namespace magsim
