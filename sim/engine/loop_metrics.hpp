#pragma once
/// The metrics stage of a loop: figures of merit from the TRUE attitude and the delivered actuator
/// outputs (never from what the flight software believes), observed at every integration step so
/// they do not depend on the log interval (docs/outputs.md defines each). Effort integrals by the
/// rectangle rule (the inputs are constant over a step); settling time = the last exit from the
/// settling band on every axis; pointing error e = max_i |wrap(command_i − attitude_i)| (the three
/// 3-2-1 Euler axes); settle time = the first step time after which e ≤ the convergence tolerance
/// at every step to the end; converged = settled. A stopped loop measured no final state: its final
/// values and the after-settle figures are NaN (null/blank in the outputs).
#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/modes/mode_sequencer.hpp"
#include "dynamics/actuators.hpp"
#include "core/attitude.hpp"
#include "sim/engine/estimation_metrics.hpp"

namespace magsim {

/// One disturbance source's torque over a loop's run (written when the run has a surface-force
/// disturbance): RMS = sqrt(∫|T|² dt / ∫dt) and the largest |T| of the steps flown.
struct DisturbanceTorqueStats {
  std::string source;          ///< the registry name (kDisturbances)
  bool on{false};              ///< the configuration turns it on (else both numbers are 0)
  double integral_T2_N2m2s{0.0};  ///< ∫|T|² dt [N²·m²·s]
  double time_s{0.0};          ///< ∫dt over the steps flown [s]
  double rms_Nm{0.0};          ///< [N·m], set by MetricsRecorder::Finish
  double max_T2_N2m2{0.0};     ///< max |T|² [N²·m²] (the square root is taken once, at the end)
  double max_Nm{0.0};          ///< max |T| [N·m], set by MetricsRecorder::Finish
};

/// The effort integrals of one flight mode (the steps it was active in).
struct ModeEffort {
  std::string mode;                      ///< the mode's name
  Eigen::Vector3d effort_applied_Nms{Eigen::Vector3d::Zero()};  ///< ∫|τ_B,i| dt [N·m·s]
  double dipole_effort_Am2s{0.0};        ///< ∫(|m_x| + |m_y| + |m_z|) dt [A·m²·s]
  double dipole_energy_A2m4s{0.0};       ///< ∫ m·m dt [A²·m⁴·s]
  double wheel_effort_Nms{0.0};          ///< ∫|τ_w| dt [N·m·s]
  double active_time_s{0.0};             ///< steps in the mode · step_s [s]
};

struct LoopMetrics {
  std::string name;
  std::string model_label;               ///< "ideal" or the field the allocation uses
  std::string model_file;
  std::string field_source{"model"};     ///< model | magnetometer (the loop's `field` key); "" for ideal
  std::string status{"ok"};              ///< ok | non_finite | rate_bound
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
  bool has_wheel{true};                  ///< false: the wheel values above and below are NaN / not written
  double settling_time_s{0.0};           ///< after it, max|error| ≤ settling band; NaN if never settled
  bool converged{false};                 ///< settled: settle_time_s is finite
  double stopped_at_s{std::nan("")};     ///< when a stopped loop stopped [s]; NaN if it ran to the end
  double settle_time_s{std::nan("")};    ///< first t after which e ≤ tolerance to the end [s]; NaN: never
  double time_in_tolerance_fraction{std::nan("")};  ///< steps with e ≤ tolerance / steps, from the first entry on
  double max_error_after_settle_rad{std::nan("")};  ///< max e over the steps from settle_time_s on [rad]
  double rms_error_after_settle_rad{std::nan("")};  ///< sqrt(mean e²) over the same steps [rad]
  double peak_dipole_commanded_Am2{0.0}; ///< max over the run of max_i |m_i| the allocation asked for [A·m²]
  double peak_dipole_applied_Am2{0.0};   ///< the same of what the rods delivered (= max_dipole_Am2) [A·m²]
  double peak_wheel_momentum_Nms{0.0};   ///< max over the steps of |h_w| [N·m·s]
  double rod_saturated_time_s{0.0};      ///< rod_saturated_steps · step_s [s]
  double wheel_saturated_time_s{0.0};    ///< wheel_saturated_steps · step_s [s]
  /// With `modes`: the effort integrals over the steps each mode was active, one entry per mode of
  /// the list (same order); they add up to the run's integrals. Empty without modes.
  std::vector<ModeEffort> mode_efforts;
  /// Flown modes {mode index, start_s, end_s (NaN: still active at the end)}; empty without `modes`.
  std::vector<ModeInterval> modes;
  double detumble_time_s{std::nan("")};  ///< end of the first bdot mode; NaN if it never ended or none
  /// Per disturbance source in kDisturbances' order; empty without a surface-force disturbance.
  std::vector<DisturbanceTorqueStats> disturbance_torques;
  /// The determination error (sim/engine/estimation_metrics.hpp); empty unless the loop determines
  /// its attitude from vectors.
  std::optional<EstimationMetrics> estimation;
};

class MetricsRecorder {
 public:
  MetricsRecorder(double settling_band_rad, double convergence_tolerance_rad)
      : settling_band_rad_(settling_band_rad), convergence_tolerance_rad_(convergence_tolerance_rad) {}

  /// With `modes`: one effort entry per mode, by name (Accumulate then adds to the active one).
  void TrackModes(const std::vector<std::string>& mode_names);

  /// The true attitude error at step time t_s [s]: wrapped command − true angles [rad]. Records
  /// whether it is outside the settling band and within the convergence tolerance, and the wheel
  /// momentum h_wheel_Nms [N·m·s] of the state at t_s.
  Eigen::Vector3d ObserveAttitude(double t_s, const Eigen::Vector3d& command_rad, const Eigen::Vector3d& attitude_rad,
                                  double h_wheel_Nms);
  /// One step of length dt_s [s] with the law's torque demand, the dipole the allocation asked for,
  /// what the actuators delivered and the active mode (its index in TrackModes' list; ignored
  /// without modes). The new sums are committed only when all are finite (a huge finite dipole can
  /// overflow m·m); returns false, changing nothing, otherwise.
  bool Accumulate(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& m_commanded_B_Am2, const ActuatorOutput& out,
                  bool near_singular, double dt_s, std::size_t mode = 0);
  /// One step of length dt_s [s] with the torque of every disturbance source (kDisturbances' order;
  /// call only when metrics.disturbance_torques holds one entry per source).
  void AccumulateDisturbances(std::span<const Eigen::Vector3d> T_sources_B_Nm, double dt_s);
  /// At the last step (t = duration): the final true attitude and error [rad].
  void RecordFinal(const Eigen::Vector3d& attitude_rad, const Eigen::Vector3d& error_rad);
  /// After the run: settling, settle and convergence figures and the saturation times. A loop that
  /// stopped (not alive, at metrics.stopped_at_s) never reached the last step: its final values and
  /// every figure that needs the end of the run are NaN, its integrals and peaks cover the steps it flew.
  void Finish(double wheel_momentum_Nms, double end_time_s, double dt_s, bool alive);

  LoopMetrics metrics;

 private:
  /// The step's terms added to the effort of flight mode `mode` (with modes only).
  void AccumulateMode(std::size_t mode, const ActuatorOutput& out, double dt_s);

  double settling_band_rad_;
  double convergence_tolerance_rad_;
  double last_unsettled_time_s_{0.0};
  bool ever_unsettled_{false};
  // The current run of steps within the convergence tolerance (from streak_start_s_ on): if it
  // lasts to the end, it is the settled part of the run.
  bool inside_{false};
  bool entered_{false};                  ///< some step was within the tolerance
  double streak_start_s_{0.0};
  long long streak_steps_{0};
  double streak_sum_sq_rad2_{0.0};
  double streak_max_rad_{0.0};
  long long steps_since_entry_{0};       ///< observed steps from the first entry on
  long long inside_since_entry_{0};      ///< ... of which within the tolerance
};

// Defined here, not in the .cpp: they run for every loop at every step, and inlining them into the
// step loop keeps BM_PaperManeuver where it was before the stages were split out.
inline Eigen::Vector3d MetricsRecorder::ObserveAttitude(double t, const Eigen::Vector3d& command, const Eigen::Vector3d& attitude,
                                                        double h_wheel) {
  const Eigen::Vector3d error(WrapPi(command.x() - attitude.x()), WrapPi(command.y() - attitude.y()),
                              WrapPi(command.z() - attitude.z()));
  const double e = error.cwiseAbs().maxCoeff();
  if (e > settling_band_rad_) {
    last_unsettled_time_s_ = t;
    ever_unsettled_ = true;
  }
  if (e <= convergence_tolerance_rad_) {
    if (!inside_) {  // a new run of steps within the tolerance starts here
      inside_ = true;
      entered_ = true;
      streak_start_s_ = t;
      streak_steps_ = 0;
      streak_sum_sq_rad2_ = 0.0;
      streak_max_rad_ = 0.0;
    }
    ++streak_steps_;
    streak_sum_sq_rad2_ += e * e;
    streak_max_rad_ = std::max(streak_max_rad_, e);
    ++inside_since_entry_;
  } else {
    inside_ = false;
  }
  steps_since_entry_ += entered_;
  metrics.peak_wheel_momentum_Nms = std::max(metrics.peak_wheel_momentum_Nms, std::fabs(h_wheel));
  return error;
}

inline bool MetricsRecorder::Accumulate(const Eigen::Vector3d& T_c_B, const Eigen::Vector3d& m_commanded_B,
                                        const ActuatorOutput& out, bool near_singular, double dt, std::size_t mode) {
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
  M.peak_dipole_commanded_Am2 = std::max(M.peak_dipole_commanded_Am2, m_commanded_B.cwiseAbs().maxCoeff());
  if (!M.mode_efforts.empty()) AccumulateMode(mode, out, dt);  // out of line: Accumulate stays small enough to inline
  return true;
}

inline void MetricsRecorder::AccumulateDisturbances(std::span<const Eigen::Vector3d> T_sources, double dt) {
  for (std::size_t i = 0; i < T_sources.size(); ++i) {
    DisturbanceTorqueStats& d = metrics.disturbance_torques[i];
    const double T2 = T_sources[i].squaredNorm();
    d.integral_T2_N2m2s += T2 * dt;
    d.time_s += dt;
    d.max_T2_N2m2 = std::max(d.max_T2_N2m2, T2);
  }
}

}  // namespace magsim
