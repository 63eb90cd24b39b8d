#pragma once
/// The control-law stage of a loop (docs/architecture.md "per loop"): from what the flight software
/// knows (sensors/measurement.hpp) and the commanded attitude to a demand for the allocation. A law
/// either asks for a torque (the PD law: T_c, which the allocation turns into rod dipoles and wheel
/// torque) or commands a dipole directly (B-dot, momentum unloading: m_direct, added to the
/// allocated dipole), or both. A flight-mode switch is itself a ControlLaw that delegates to the law
/// of the active mode, so new laws and modes plug in without touching the step loop.
/// Sampled at the control period; the output is held until the next sample (zero-order hold).
#include <Eigen/Core>

#include "sensors/measurement.hpp"

namespace magsim {

struct LawOutput {
  Eigen::Vector3d T_c_B_Nm{Eigen::Vector3d::Zero()};        ///< torque demand in body axes [N·m]
  Eigen::Vector3d m_direct_B_Am2{Eigen::Vector3d::Zero()};  ///< dipole commanded directly [A·m²]
  bool has_direct_dipole{false};                            ///< m_direct is added after the allocation
};

class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  /// One control sample at time_s [s] (integer tick × step, from the run start): advances the law's own
  /// state. command_rad: commanded roll, pitch, yaw of B relative to O [rad]. Never throws.
  virtual LawOutput Sample(const Measurement& measurement, const Eigen::Vector3d& command_rad, double time_s) = 0;
  /// Its flight mode starts at this sample (before Sample): the law starts its own state again.
  virtual void Restart(const Measurement& measurement) = 0;
};

}  // namespace magsim
