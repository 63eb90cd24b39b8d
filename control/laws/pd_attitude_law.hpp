#pragma once
/// The paper's attitude law (Section 4.5) as a loop stage: e = command − ESTIMATED 3-2-1 angles (each
/// wrapped into (−π, π]), then the filtered PD of pd_controller.hpp, T_c = P[e + D·N(e − x)].
/// derivative on the measurement: the filter runs on −angle instead of e, so a command step gives no
/// derivative kick; it starts at its steady value −(initial attitude). On the error it starts at 0, as
/// a transfer-function block does (the paper's derivative kick at t = 0). Never throws after
/// construction; finite inputs give finite outputs.
#include <array>
#include <memory>

#include <Eigen/Core>

#include "control/laws/control_law.hpp"
#include "control/laws/pd_controller.hpp"

namespace magsim {

class PdAttitudeLaw final : public ControlLaw {
 public:
  /// Throws InputError for bad gains or period (DiscretePdController). initial_attitude_rad: roll,
  /// pitch, yaw of B relative to O at t = 0 [rad].
  PdAttitudeLaw(const std::array<PdGains, 3>& gains_xyz, double sample_period_s, bool derivative_on_measurement,
                const Eigen::Vector3d& initial_attitude_rad);
  LawOutput Sample(const Measurement& measurement, const Eigen::Vector3d& command_rad, double time_s) override;
  /// Starts the filter again as at t = 0, from the estimated attitude: a flight mode entering pointing
  /// (control/modes/flight_modes.hpp).
  void Restart(const Measurement& measurement) override { RestartFrom(measurement.attitude_est_rad); }
  /// … from attitude_rad (roll, pitch, yaw of B relative to O) [rad].
  void RestartFrom(const Eigen::Vector3d& attitude_rad);

 private:
  DiscretePdController controller_;
  bool derivative_on_measurement_;
  PdState state_;
};

}  // namespace magsim
