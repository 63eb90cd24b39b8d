#pragma once
/// The closed-loop simulation of paper Section 4.5: K loops (ideal, dipole, igrf, … as configured)
/// flying the same orbit, epoch, command schedule and controller. Per integration step the orbit,
/// Earth rotation and the TRUE field are computed once and shared; each loop then
///   1. measures its 3-2-1 angles of B relative to O (perfect attitude knowledge),
///   2. at control samples: runs the filtered PD law, and (allocation loops) computes rod dipoles and
///      wheel torque from ITS field model in body axes (Eq. 24 or least squares), held until the next
///      sample (zero-order hold),
///   3. applies them through the actuator limits against the true field (m × B_true + τ_w ŷ),
///   4. adds disturbances and advances its rigid body one RK4 step,
///   5. accumulates its effort integrals (rectangle rule: inputs are constant over a step).
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/mode_sequencer.hpp"
#include "sim/scenario_config.hpp"

namespace magsim {

/// One logged sample of one loop (all SI; the CSV writer converts to the units in its header).
struct LoopSample {
  double time_s;
  std::array<double, 3> attitude_rad;    ///< roll, pitch, yaw of B relative to O
  Eigen::Vector3d w_BI_B_rad_s;
  Eigen::Vector3d T_commanded_B_Nm;      ///< controller output T_c
  Eigen::Vector3d T_applied_B_Nm;        ///< m × B_true + τ_w ŷ (ideal: T_c)
  Eigen::Vector3d m_B_Am2;               ///< delivered dipole (y = 0)
  double tau_wheel_Nm;
  double wheel_momentum_Nms;
  Eigen::Vector3d B_model_B_T;           ///< the loop's model field in body axes (ideal: NaN)
  Eigen::Vector3d B_true_B_T;
  std::size_t mode{0};                   ///< index of the active flight mode (config `modes`; 0 without)
};

struct LoopMetrics {
  std::string name;
  std::string model_label;               ///< "ideal" or the model used by the allocation
  std::string model_file;
  std::string status{"ok"};              ///< ok | non_finite
  std::string message;
  std::array<double, 3> final_attitude_rad{0, 0, 0};
  std::array<double, 3> final_error_rad{0, 0, 0};  ///< final command − final attitude
  Eigen::Vector3d effort_commanded_Nms{Eigen::Vector3d::Zero()};  ///< ∫|T_c,i| dt
  Eigen::Vector3d effort_applied_Nms{Eigen::Vector3d::Zero()};    ///< ∫|τ_B,i| dt
  double dipole_effort_Am2s{0.0};        ///< ∫(|m_x| + |m_z|) dt
  double dipole_energy_A2m4s{0.0};       ///< ∫ m·m dt
  double wheel_effort_Nms{0.0};          ///< ∫|τ_w| dt
  double max_dipole_Am2{0.0};            ///< max over the run of max(|m_x|, |m_z|)
  double final_wheel_momentum_Nms{0.0};
  long long rod_saturated_steps{0};
  long long wheel_saturated_steps{0};
  long long near_singular_steps{0};
  double settling_time_s{0.0};           ///< after it, max|error| ≤ settling band; NaN if never settled
  bool converged{false};                 ///< max|final error| ≤ convergence tolerance
  /// Flown modes {mode index, start_s, end_s (NaN: still active at the end)}; empty without `modes`.
  std::vector<ModeInterval> modes;
  double detumble_time_s{std::nan("")};  ///< end of the first bdot mode; NaN if it never ended or none
};

struct RunSummary {
  std::vector<LoopMetrics> loops;
  std::string truth_label;
  std::string truth_model_file;
  long long steps{0};
  double wall_time_s{0.0};
  double bdot_gain_resolved{std::nan("")};  ///< the B-dot gain flown (k* when avanzini_giulietti); NaN without bdot
};

/// Called for every logged sample; loop_index follows the configuration's `loops` order.
using SampleSink = std::function<void(std::size_t loop_index, const LoopSample& sample)>;

/// Called every kProgressIntervalSteps steps with the number of steps done (for a progress display).
using ProgressSink = std::function<void(long long steps_done)>;
inline constexpr long long kProgressIntervalSteps = 1 << 16;

/// Runs the scenario. Throws InputError for unusable configurations (missing files, dates outside a
/// model's validity, non-physical inertia). `sink` and `progress` may be empty.
RunSummary RunClosedLoop(const ScenarioConfig& config, const SampleSink& sink = {}, const ProgressSink& progress = {});

/// What a run would use, found without running it: every check RunClosedLoop makes before its
/// first step (model files, validity over the whole run, inertia, gains, actuator limits).
struct ScenarioCheck {
  std::string truth_label;
  std::string truth_model_file;
  std::vector<std::string> loop_models;  ///< per loop, its model's label ("ideal ..." for the ideal loop)
  double bdot_gain_resolved{std::nan("")};  ///< as RunSummary
};
/// Throws InputError exactly where RunClosedLoop would.
ScenarioCheck CheckScenario(const ScenarioConfig& config);

/// 100 (E_dipole − E_igrf) / E_igrf, NaN when E_igrf = 0.
double PenaltyPercent(double e_model, double e_reference);

}  // namespace magsim
