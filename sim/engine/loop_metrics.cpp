#include "loop_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "core/attitude.hpp"

namespace magsim {

void MetricsRecorder::RecordFinal(const Eigen::Vector3d& attitude, const Eigen::Vector3d& error) {
  metrics.final_attitude_rad = {attitude.x(), attitude.y(), attitude.z()};
  metrics.final_error_rad = {error.x(), error.y(), error.z()};
}

void MetricsRecorder::Finish(double h_w, double end_time_s, double dt, bool alive) {
  LoopMetrics& M = metrics;
  M.final_wheel_momentum_Nms = h_w;
  M.settling_time_s = !ever_unsettled_ ? 0.0 : last_unsettled_time_s_ >= end_time_s ? std::nan("") : last_unsettled_time_s_ + dt;
  double worst = 0.0;
  for (double e : M.final_error_rad) worst = std::max(worst, std::fabs(e));
  M.converged = alive && worst <= convergence_tolerance_rad_;
  if (!alive) M.settling_time_s = std::nan("");
  for (DisturbanceTorqueStats& d : M.disturbance_torques) {
    d.rms_Nm = d.time_s > 0.0 ? std::sqrt(d.integral_T2_N2m2s / d.time_s) : 0.0;
    d.max_Nm = std::sqrt(d.max_T2_N2m2);
  }
}

}  // namespace magsim
