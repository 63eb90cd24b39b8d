#pragma once
/// An environment torque on the plant as a stage of its own (Basilisk's dynamic effectors are the
/// model): evaluated once per integration step from the TRUE attitude and environment, held over the
/// step, added to the actuators' magnetic torque. The disturbances of a run come from the registry
/// (registry.cpp), one line per source, in a fixed order (the sum is always formed in that order,
/// so results do not depend on anything else). A source the configuration leaves off is not built.
#include <array>
#include <memory>
#include <span>
#include <string_view>

#include <Eigen/Core>

#include "dynamics/disturbances/disturbance_config.hpp"
#include "dynamics/disturbances/surfaces.hpp"
#include "environment/atmosphere.hpp"

namespace magsim {

/// The truth a disturbance may read at a step (references valid during the call).
struct DisturbanceInputs {
  const Eigen::Matrix3d& R_BI;        ///< inertial → body [-]
  const Eigen::Vector3d& r_I_m;       ///< position in I [m]
  const Eigen::Vector3d& B_true_B_T;  ///< true field in body axes [T]
  // Read by the surface-force stages only (the defaults leave the other stages' callers unchanged).
  Eigen::Vector3d v_I_m_s{Eigen::Vector3d::Zero()};    ///< velocity in I [m/s]
  Eigen::Vector3d r_Sun_I_m{Eigen::Vector3d::Zero()};  ///< the Sun from the Earth's centre in I [m] (zero when off)
  double illuminated_fraction{1.0};                    ///< ν ∈ [0, 1] (environment/shadow.hpp) [-]
  double t_s{0.0};                                     ///< time since the epoch [s]
  /// (r_Sun − r) / |r_Sun − r|, the unit vector from the satellite to the Sun in I, and |r_Sun − r| [m]:
  /// the environment's, shared with the sun sensor (zero when the Sun is off).
  Eigen::Vector3d sun_direction_I{Eigen::Vector3d::Zero()};
  double sun_distance_m{0.0};
};

class Disturbance {
 public:
  virtual ~Disturbance() = default;
  /// The torque on the body [N·m]. Never throws; finite for finite inputs.
  virtual Eigen::Vector3d Torque_B_Nm(const DisturbanceInputs& in) const = 0;
};

/// What the stages are built from.
struct DisturbanceSetup {
  const DisturbanceConfig& config;       ///< which sources are on
  const Eigen::Matrix3d& inertia_kgm2;   ///< the body's (scaled) inertia [kg·m²]
  std::span<const Facet> facets;         ///< the outer surface (empty without one)
  AtmosphereConfig atmosphere;           ///< the density model of the aerodynamic stage
};

struct DisturbanceEntry {
  std::string_view name;    ///< its key under `disturbances`
  std::string_view doc;
  std::string_view column;  ///< its log columns T_<column>_x_Nm … (sim/engine/loop.hpp)
  /// The stage, or null when the configuration leaves this source off.
  std::unique_ptr<Disturbance> (*make)(const DisturbanceSetup& setup);
  /// True when the stage reads the Sun (r_Sun_I_m, illuminated_fraction) with this configuration.
  bool (*reads_sun)(const DisturbanceSetup& setup);
};

extern const std::array<DisturbanceEntry, 4> kDisturbances;

}  // namespace magsim
