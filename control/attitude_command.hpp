#pragma once
/// The commanded attitude schedule (`commands`): 3-2-1 angles of B relative to O from time_s on, the
/// last entry whose time is ≤ t being active (before the first entry, the first).
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

struct AttitudeCommand {
  double time_s{0.0};                         ///< start of this command [s]
  std::array<double, 3> angles_rad{0, 0, 0};  ///< roll, pitch, yaw of B relative to O [rad]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    // The full 3-2-1 range: roll and yaw once around (±180° name the same angle), pitch open at ±90°,
    // where the 3-2-1 roll and yaw are not defined (gimbal lock) and neither is the PD's Euler error.
    // The PD wraps each error into (−180°, 180°] (pd_attitude_law.hpp), so a command across ±180°
    // turns the short way.
    const Range once_around = Range::Closed(-180, 180);
    v(Number("time_s", time_s).Unit(units::kSeconds).In(Range::RightOpen(0, 1e8)).Doc("start time of the command"));
    v(Number("roll_deg", angles_rad[0]).Unit(units::kDegrees).In(once_around).Rule("roll must be within ±180°").Doc("roll"));
    v(Number("pitch_deg", angles_rad[1]).Unit(units::kDegrees).In(Range::Open(-90, 90))
          .Rule("pitch must be strictly within ±90° (3-2-1 angles are singular there)").Doc("pitch"));
    v(Number("yaw_deg", angles_rad[2]).Unit(units::kDegrees).In(once_around).Rule("yaw must be within ±180°").Doc("yaw"));
  }
};

/// The active command at step time t [s]; `cursor` carries the search from step to step (times never
/// decrease), so a lookup is O(1) amortised.
class CommandSchedule {
 public:
  explicit CommandSchedule(const std::vector<AttitudeCommand>& commands) : commands_(commands) {}
  Eigen::Vector3d At(double t_s) {
    while (cursor_ + 1 < commands_.size() && commands_[cursor_ + 1].time_s <= t_s) ++cursor_;
    const auto& a = commands_[cursor_].angles_rad;
    return {a[0], a[1], a[2]};
  }

 private:
  const std::vector<AttitudeCommand>& commands_;
  std::size_t cursor_{0};
};

}  // namespace magsim
