#include "loop_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "core/attitude.hpp"

namespace magsim {

void MetricsRecorder::RecordFinal(const Eigen::Vector3d& attitude, const Eigen::Vector3d& error) {
  metrics.final_attitude_rad = {attitude.x(), attitude.y(), attitude.z()};
  metrics.final_error_rad = {error.x(), error.y(), error.z()};
}

void MetricsRecorder::TrackModes(const std::vector<std::string>& mode_names) {
  metrics.mode_efforts.clear();
  for (const std::string& name : mode_names) metrics.mode_efforts.push_back(ModeEffort{name});
}

void MetricsRecorder::AccumulateMode(std::size_t mode, const ActuatorOutput& out, double dt) {
  // The same terms as the run's sums (finite terms whose sums stayed finite there: so do these).
  ModeEffort& E = metrics.mode_efforts[mode];
  const Eigen::Vector3d& m_B = out.m_B_Am2;
  E.effort_applied_Nms += out.tau_B_Nm.cwiseAbs() * dt;
  E.dipole_effort_Am2s += (std::fabs(m_B.x()) + std::fabs(m_B.y()) + std::fabs(m_B.z())) * dt;
  E.dipole_energy_A2m4s += m_B.squaredNorm() * dt;
  E.wheel_effort_Nms += std::fabs(out.tau_wheel_Nm) * dt;
  E.active_time_s += dt;
}

void MetricsRecorder::Finish(double h_w, double end_time_s, double dt, bool alive) {
  LoopMetrics& M = metrics;
  M.final_wheel_momentum_Nms = h_w;
  M.settling_time_s = !ever_unsettled_ ? 0.0 : last_unsettled_time_s_ >= end_time_s ? std::nan("") : last_unsettled_time_s_ + dt;
  M.rod_saturated_time_s = static_cast<double>(M.rod_saturated_steps) * dt;
  M.wheel_saturated_time_s = static_cast<double>(M.wheel_saturated_steps) * dt;
  M.peak_dipole_applied_Am2 = M.max_dipole_Am2;
  // The last observed step was the final instant (the same error as final_error_rad): within the
  // tolerance there ⇔ a run of steps within it reaches the end ⇔ settled.
  if (alive && inside_) {
    M.settle_time_s = streak_start_s_;
    M.max_error_after_settle_rad = streak_max_rad_;
    M.rms_error_after_settle_rad = std::sqrt(streak_sum_sq_rad2_ / static_cast<double>(streak_steps_));
  }
  if (alive && entered_) {
    M.time_in_tolerance_fraction = static_cast<double>(inside_since_entry_) / static_cast<double>(steps_since_entry_);
  }
  M.converged = alive && inside_;
  if (!alive) {  // it never reached the end: nothing final was measured
    const double nan = std::nan("");
    M.settling_time_s = nan;
    M.final_attitude_rad = {nan, nan, nan};
    M.final_error_rad = {nan, nan, nan};
    M.final_wheel_momentum_Nms = nan;
  }
  if (!M.has_wheel) {  // a magnetorquer-only spacecraft: no wheel value exists
    const double nan = std::nan("");
    M.wheel_effort_Nms = M.final_wheel_momentum_Nms = M.peak_wheel_momentum_Nms = M.wheel_saturated_time_s = nan;
    for (ModeEffort& e : M.mode_efforts) e.wheel_effort_Nms = nan;
  }
  for (DisturbanceTorqueStats& d : M.disturbance_torques) {
    d.rms_Nm = d.time_s > 0.0 ? std::sqrt(d.integral_T2_N2m2s / d.time_s) : 0.0;
    d.max_Nm = std::sqrt(d.max_T2_N2m2);
  }
}

}  // namespace magsim
