#pragma once
/// An environment torque on the plant as a stage of its own (Basilisk's dynamic effectors are the
/// model): evaluated once per integration step from the TRUE attitude and environment, held over the
/// step, added to the actuators' magnetic torque. The disturbances of a run come from the registry
/// (registry.cpp), one line per source, in a fixed order (the sum is always formed in that order,
/// so results do not depend on anything else). A source the configuration leaves off is not built.
#include <array>
#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "dynamics/disturbances/disturbance_config.hpp"

namespace magsim {

/// The truth a disturbance may read at a step (references valid during the call).
struct DisturbanceInputs {
  const Eigen::Matrix3d& R_BI;        ///< inertial → body [-]
  const Eigen::Vector3d& r_I_m;       ///< position in I [m]
  const Eigen::Vector3d& B_true_B_T;  ///< true field in body axes [T]
};

class Disturbance {
 public:
  virtual ~Disturbance() = default;
  /// The torque on the body [N·m]. Never throws; finite for finite inputs.
  virtual Eigen::Vector3d Torque_B_Nm(const DisturbanceInputs& in) const = 0;
};

struct DisturbanceEntry {
  std::string_view name;   ///< its key under `disturbances`
  std::string_view doc;
  /// The stage, or null when `config` leaves this source off. inertia_kgm2: the body's (scaled) inertia.
  std::unique_ptr<Disturbance> (*make)(const DisturbanceConfig& config, const Eigen::Matrix3d& inertia_kgm2);
};

extern const std::array<DisturbanceEntry, 2> kDisturbances;

}  // namespace magsim
