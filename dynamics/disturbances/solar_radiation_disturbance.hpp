#pragma once
/// The solar radiation pressure torque on the spacecraft's facets as a disturbance stage: per sunlit
/// facet the absorbed, specular and diffuse parts of srp_torque.hpp,
///   F = −ν P A cos θ [ (1 − ρ_s) ŝ + 2 (ρ_s cos θ + ρ_d / 3) n̂ ],   τ = r_cp × F,
/// with P from the Sun's actual distance and ν the illuminated fraction of the step's environment
/// (environment/shadow.hpp). Zero, and nothing computed, in the umbra (ν = 0). The direction to the
/// Sun in I and its distance are the same for every loop at a step: computed once per step (the
/// first loop's call); the other loops only rotate ŝ into their body axes.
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
  // What the last call's step shares with every loop, keyed by its time and positions.
  mutable double cached_t_s_{-1.0};
  mutable Eigen::Vector3d cached_r_I_m_{Eigen::Vector3d::Zero()};
  mutable Eigen::Vector3d cached_r_Sun_I_m_{Eigen::Vector3d::Zero()};
  mutable Eigen::Vector3d cached_s_I_{Eigen::Vector3d::UnitX()};  ///< unit vector satellite → Sun in I [-]
  mutable double cached_sun_distance_m_{0.0};
};

}  // namespace magsim
