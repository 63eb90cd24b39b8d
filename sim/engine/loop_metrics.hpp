#pragma once
/// The metrics stage of a loop: figures of merit from the TRUE attitude and the delivered actuator
/// outputs (never from what the flight software believes). Effort integrals by the rectangle rule
/// (the inputs are constant over a step); settling time = the last exit from the settling band on
/// every axis; convergence = every final error within the tolerance.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/modes/mode_sequencer.hpp"
#include "dynamics/actuators.hpp"
#include "core/attitude.hpp"
#include "sim/engine/estimation_metrics.hpp"

namespace magsim {

struct LoopMetrics {
  std::string name;
  std::string model_label;               ///< "ideal" or the field the allocation uses
  std::string model_file;
  std::string field_source{"model"};     ///< model | magnetometer (the loop's `field` key); "" for ideal
  std::string status{"ok"};              ///< ok | non_finite
  std::string message;
  std::array<double, 3> final_attitude_rad{0, 0, 0};
  std::array<double, 3> final_error_rad{0, 0, 0};  ///< final command − final attitude
  Eigen::Vector3d effort_commanded_Nms{Eigen::Vector3d::Zero()};  ///< ∫|T_c,i| dt
  Eigen::Vector3d effort_applied_Nms{Eigen::Vector3d::Zero()};    ///< ∫|τ_B,i| dt
  double dipole_effort_Am2s{0.0};        ///< ∫(|m_x| + |m_y| + |m_z|) dt
  double dipole_energy_A2m4s{0.0};       ///< ∫ m·m dt
  double wheel_effort_Nms{0.0};          ///< ∫|τ_w| dt
  double max_dipole_Am2{0.0};            ///< max over the run of max_i |m_i|
  double final_wheel_momentum_Nms{0.0};
  long long rod_saturated_steps{0};
  long long wheel_saturated_steps{0};
  long long near_singular_steps{0};
  double settling_time_s{0.0};           ///< after it, max|error| ≤ settling band; NaN if never settled
  bool converged{false};                 ///< max|final error| ≤ convergence tolerance
  /// Flown modes {mode index, start_s, end_s (NaN: still active at the end)}; empty without `modes`.
  std::vector<ModeInterval> modes;
  double detumble_time_s{std::nan("")};  ///< end of the first bdot mode; NaN if it never ended or none
  /// The determination error (sim/engine/estimation_metrics.hpp); empty unless the loop determines
  /// its attitude from vectors.
  std::optional<EstimationMetrics> estimation;
};

class MetricsRecorder {
 public:
  MetricsRecorder(double settling_band_rad, double convergence_tolerance_rad)
      : settling_band_rad_(settling_band_rad), convergence_tolerance_rad_(convergence_tolerance_rad) {}

  /// The true attitude error at step time t_s [s]: wrapped command − true angles [rad], and records
  /// whether it is outside the settling band.
  Eigen::Vector3d ObserveAttitude(double t_s, const Eigen::Vector3d& command_rad, const Eigen::Vector3d& attitude_rad);
  /// One step of length dt_s [s] with the law's torque demand and what the actuators delivered.
  /// The new sums are committed only when all are finite (a huge finite dipole can overflow m·m);
  /// returns false, changing nothing, otherwise.
  bool Accumulate(const Eigen::Vector3d& T_c_B_Nm, const ActuatorOutput& out, bool near_singular, double dt_s);
  /// At the last step (t = duration): the final true attitude and error [rad].
  void RecordFinal(const Eigen::Vector3d& attitude_rad, const Eigen::Vector3d& error_rad);
  /// After the run: settling time and convergence (alive = the state stayed finite; a stopped loop
  /// keeps zero final angles: it never reached the last step).
  void Finish(double wheel_momentum_Nms, double end_time_s, double dt_s, bool alive);

  LoopMetrics metrics;

 private:
  double settling_band_rad_;
  double convergence_tolerance_rad_;
  double last_unsettled_time_s_{0.0};
  bool ever_unsettled_{false};
};

// Defined here, not in the .cpp: they run for every loop at every step, and inlining them into the
// step loop keeps BM_PaperManeuver where it was before the stages were split out.
inline Eigen::Vector3d MetricsRecorder::ObserveAttitude(double t, const Eigen::Vector3d& command, const Eigen::Vector3d& attitude) {
  const Eigen::Vector3d error(WrapPi(command.x() - attitude.x()), WrapPi(command.y() - attitude.y()),
                              WrapPi(command.z() - attitude.z()));
  if (error.cwiseAbs().maxCoeff() > settling_band_rad_) {
    last_unsettled_time_s_ = t;
    ever_unsettled_ = true;
  }
  return error;
}

inline bool MetricsRecorder::Accumulate(const Eigen::Vector3d& T_c_B, const ActuatorOutput& out, bool near_singular, double dt) {
  LoopMetrics& M = metrics;
  const Eigen::Vector3d& m_B = out.m_B_Am2;
  const Eigen::Vector3d effort_commanded = M.effort_commanded_Nms + T_c_B.cwiseAbs() * dt;
  const Eigen::Vector3d effort_applied = M.effort_applied_Nms + out.tau_B_Nm.cwiseAbs() * dt;
  const double dipole_effort = M.dipole_effort_Am2s + (std::fabs(m_B.x()) + std::fabs(m_B.y()) + std::fabs(m_B.z())) * dt;
  const double dipole_energy = M.dipole_energy_A2m4s + m_B.squaredNorm() * dt;
  const double wheel_effort = M.wheel_effort_Nms + std::fabs(out.tau_wheel_Nm) * dt;
  if (!effort_commanded.allFinite() || !effort_applied.allFinite() || !std::isfinite(dipole_effort) ||
      !std::isfinite(dipole_energy) || !std::isfinite(wheel_effort)) {
    return false;
  }
  M.rod_saturated_steps += out.rod_saturated;
  M.wheel_saturated_steps += out.wheel_saturated;
  M.near_singular_steps += near_singular;
  M.effort_commanded_Nms = effort_commanded;
  M.effort_applied_Nms = effort_applied;
  M.dipole_effort_Am2s = dipole_effort;
  M.dipole_energy_A2m4s = dipole_energy;
  M.wheel_effort_Nms = wheel_effort;
  M.max_dipole_Am2 = std::max({M.max_dipole_Am2, std::fabs(m_B.x()), std::fabs(m_B.y()), std::fabs(m_B.z())});
  return true;
}


}  // namespace magsim
