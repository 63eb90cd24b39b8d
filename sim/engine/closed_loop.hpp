#pragma once
/// The closed-loop simulation of paper Section 4.5: K loops (ideal, dipole, igrf, mag, … as configured)
/// flying the same orbit, epoch, command schedule and controller. Per integration step the
/// environment (orbit, Earth rotation, TRUE field; sim/engine/loop_environment.hpp) is computed once and
/// shared; each loop then runs its stages (sim/engine/loop_stages.hpp):
///   1. at control samples: sensing (what its flight software knows), control law, allocation with
///      ITS field (model rotated with the estimated attitude, or magnetometer), held until the next
///      sample (zero-order hold),
///   2. actuators against the true field (m × B_true + τ_w ŷ, limits, duty cycle),
///   3. disturbances and one RK4 step of its rigid body,
///   4. metrics from the truth (rectangle rule: inputs are constant over a step).
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/engine/loop_metrics.hpp"
#include "sim/engine/scenario_config.hpp"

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
  Eigen::Vector3d B_model_B_T;           ///< the field the allocation uses, body axes: model or magnetometer (ideal: NaN)
  Eigen::Vector3d B_true_B_T;
  // Sensor columns (written when the run models sensors, ScenarioConfig::SensorColumns()).
  Eigen::Vector3d b_meas_B_T;            ///< magnetometer reading of the last control sample [T]
  Eigen::Vector3d attitude_est_rad;      ///< estimated roll, pitch, yaw of the last control sample [rad]
  double rod_on_fraction;                ///< fraction of the step the rods were on [-]
  double m_y_B_Am2;                      ///< delivered y dipole (a y rod) [A·m²]
  std::size_t mode{0};                   ///< index of the active flight mode (config `modes`; 0 without)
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

/// Called every kProgressIntervalSteps steps with the number of steps done (for a progress display,
/// and as the safe point where a signal stops a run: 4096 steps are a few milliseconds of a
/// three-loop run).
using ProgressSink = std::function<void(long long steps_done)>;
inline constexpr long long kProgressIntervalSteps = 1 << 12;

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
