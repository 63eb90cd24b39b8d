#pragma once
/// The solar radiation pressure torque on the spacecraft's facets as a disturbance stage: per sunlit
/// facet the absorbed, specular and diffuse parts of srp_torque.hpp,
///   F = −ν P A cos θ [ (1 − ρ_s) ŝ + 2 (ρ_s cos θ + ρ_d / 3) n̂ ],   τ = r_cp × F,
/// with P from the Sun's actual distance and ν the illuminated fraction of the step's environment
/// (environment/shadow.hpp). Zero, and nothing computed, in the umbra (ν = 0).
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "dynamics/disturbances/disturbance.hpp"
#include "dynamics/disturbances/surfaces.hpp"

namespace magsim {

class SolarRadiationDisturbance final : public Disturbance {
 public:
  /// Reads DisturbanceInputs::r_Sun_I_m and illuminated_fraction: the builder turns the Sun on.
  explicit SolarRadiationDisturbance(std::vector<Facet> facets) : facets_(std::move(facets)) {}
  Eigen::Vector3d Torque_B_Nm(const DisturbanceInputs& in) const override;

 private:
  std::vector<Facet> facets_;
};

}  // namespace magsim
