#include "pd_attitude_law.hpp"

#include "core/attitude.hpp"

namespace magsim {

PdAttitudeLaw::PdAttitudeLaw(const std::array<PdGains, 3>& gains_xyz, double sample_period_s,
                             bool derivative_on_measurement, const Eigen::Vector3d& initial_attitude_rad)
    : controller_(gains_xyz, sample_period_s), derivative_on_measurement_(derivative_on_measurement) {
  RestartFrom(initial_attitude_rad);
}

void PdAttitudeLaw::RestartFrom(const Eigen::Vector3d& attitude_rad) {
  state_ = PdState{};
  if (derivative_on_measurement_) state_.filter_rad = -attitude_rad;
}

LawOutput PdAttitudeLaw::Sample(const Measurement& m, const Eigen::Vector3d& command, double /*time_s*/) {
  const Eigen::Vector3d& a = m.attitude_est_rad;
  const Eigen::Vector3d error(WrapPi(command.x() - a.x()), WrapPi(command.y() - a.y()), WrapPi(command.z() - a.z()));
  // With the derivative on the measurement the filter runs on −attitude; shifting its state by the
  // command makes DiscretePdController's (e − x) equal (−attitude − x_measured).
  PdState shifted = state_;
  if (derivative_on_measurement_) shifted.filter_rad += command;
  LawOutput out;
  out.T_c_B_Nm = controller_.Output(error, shifted);
  PdState next = controller_.Update(error, shifted);
  if (derivative_on_measurement_) next.filter_rad -= command;
  state_ = next;
  return out;
}

}  // namespace magsim
