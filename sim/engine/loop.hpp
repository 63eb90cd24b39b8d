#pragma once
/// One loop of the closed loop (docs/architecture.md): a chain of stages, each chosen once at set-up
/// (sim/engine/loop_builder.hpp), talking through small value structs. Per control sample the flight
/// software runs, in this order (Sample):
///   sense      sensors/sensor_suite.hpp          truth → readings (ideal sensors: the truth)
///   estimate   estimation/attitude_estimator.hpp readings (+ truth for truth_plus_noise) → attitude estimate
///   field      the loop's field in body axes: its on-board model rotated with the estimate, or the reading
///   mode, law  control/modes/, control/laws/      Measurement, command → LawOutput (T_c and/or a dipole)
///   allocate   control/allocation/                LawOutput, field → rod dipoles and wheel torque
/// and its outputs are held until the next sample (zero-order hold). Per integration step the
/// hardware and the plant run: actuate (dynamics/actuator_stage.hpp, against the TRUE field),
/// disturb (dynamics/disturbances/), integrate (dynamics/rigid_body_batch.hpp, all loops together)
/// and record (metrics from the truth, sim/engine/loop_metrics.hpp; log rows, log_layout.hpp).
#include <limits>
#include <memory>
#include <span>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "control/allocation/allocator.hpp"
#include "control/laws/control_law.hpp"
#include "control/modes/flight_modes.hpp"
#include "core/quaternion.hpp"
#include "dynamics/actuator_stage.hpp"
#include "dynamics/disturbances/disturbance.hpp"
#include "dynamics/rigid_body.hpp"
#include "estimation/attitude_estimator.hpp"
#include "sensors/measurement.hpp"
#include "sensors/sensor_suite.hpp"
#include "sim/engine/estimation_metrics.hpp"
#include "sim/engine/log_layout.hpp"
#include "sim/engine/loop_metrics.hpp"

namespace magsim {

/// Where the flight software's field in body axes comes from.
enum class OnboardField {
  kNone,          ///< the ideal loop: no field (NaN in its log)
  kModel,         ///< the on-board model in I, rotated into B with the estimated attitude
  kMagnetometer,  ///< the magnetometer reading
};

/// What a log cell holds when the quantity does not exist (written as nan, docs/outputs.md).
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// The slots of the columns every loop log has, declared once per run (DeclareLoopColumns).
struct LoopColumns {
  std::size_t time, attitude, rate, T_c, T_applied, m_x, m_z, tau_wheel, h_wheel, B_used, B_true;
  bool sensors{false};  ///< the run models sensors or non-default rods: the sensor columns follow
  std::size_t m_y{0}, b_meas{0}, attitude_est{0}, rods_on{0};
  bool sun{false};      ///< the run computes the Sun (a sun sensor): the true Sun in B and ν follow
  std::size_t sun_B{0}, illuminated_fraction{0};
  bool estimation{false};  ///< the loops determine their attitude from vectors: the error columns follow
  std::size_t attitude_error{0}, error_angle{0}, rate_error{0}, sigma3{0}, nees{0};
  /// The run has a surface-force disturbance: T_<source>_x…z_Nm of every registry source follow, body
  /// axes, zeros for a source that is off.
  bool disturbances{false};
  std::size_t T_sources{0};
  std::size_t q_IB{0}, w_BO{0};  ///< the attitude quaternion (scalar first) and the rate relative to O
  bool wheel{true};     ///< false: no wheel, tau_wheel_Nm and h_wheel_Nms hold nan (no value)
  bool mode{false};     ///< the run flies flight modes: the last column is the mode's name
  std::size_t mode_index{0};
};

/// The columns a feature adds when it is configured (so that runs without it keep their columns).
struct LoopExtraColumns {
  bool sun{false};         ///< sun_x_B … illuminated_fraction
  bool estimation{false};  ///< the determination error, its 3σ bounds and NEES
  bool disturbances{false};  ///< a surface-force disturbance: T_<source>_* of every registry source
  bool no_wheel{false};    ///< a magnetorquer-only spacecraft: the wheel's two columns stay, holding nan
};

/// Declares the loop-log columns in `layout` (the paper configuration's 23, then the 8 sensor
/// columns when sensor_columns, the Sun's 4 and the determination's 11 when `extra` asks for them,
/// then 3 per disturbance source (kDisturbances' order) with extra.disturbances, then in every log
/// q_IB_w…z and w_BO_x…z_deg_s, then `mode` when mode_names is not empty).
LoopColumns DeclareLoopColumns(LogLayout& layout, bool sensor_columns, std::vector<std::string> mode_names,
                               LoopExtraColumns extra = {});

struct Loop {
  // Stages.
  std::unique_ptr<SensorSuite> sensors;
  std::unique_ptr<AttitudeEstimator> estimator;  ///< null: the loop knows its true attitude
  OnboardField field{OnboardField::kNone};
  const Eigen::Vector3d* B_model_I{nullptr};     ///< kModel: the model's field in I this step (environment)
  std::unique_ptr<ControlLaw> law;
  const FlightModesLaw* modes{nullptr};          ///< the law when the loop flies `modes` (mode column, history)
  std::unique_ptr<Allocator> allocator;
  std::unique_ptr<ActuatorStage> actuators;
  bool rods_off_when_sampling{false};            ///< duty < 1: the magnetometer sees no rod field
  MetricsRecorder metrics{0.0, 0.0};
  std::optional<EstimationRecorder> estimation;  ///< loops that determine their attitude from vectors

  // State.
  RigidBodyState body;
  Measurement measurement;                       ///< held from the last control sample
  LawOutput law_output;                          ///< held
  AllocationResult allocation;                   ///< held
  Eigen::Vector3d m_delivered_B_Am2{Eigen::Vector3d::Zero()};  ///< last step's delivered dipole [A·m²]
  bool alive{true};

  /// The flight software at a control sample: sense → estimate → field → mode/law → allocate.
  void Sample(const TruthSample& truth, const Eigen::Vector3d& command_rad, double t_s) {
    sensors->Sample(truth, measurement);
    if (estimator) {
      estimator->Estimate(truth, measurement);
    } else {
      IdealAttitude(truth, measurement);
    }
    if (field == OnboardField::kMagnetometer) {
      measurement.B_used_B_T = measurement.b_meas_B_T;
    } else if (field == OnboardField::kModel) {
      measurement.B_used_B_T = measurement.R_BI_est * *B_model_I;
    }
    law_output = law->Sample(measurement, command_rad, t_s);
    allocation = AllocateLawOutput(*allocator, law_output, measurement.B_used_B_T);
  }

  /// The held commands through the hardware, against the TRUE field, this step.
  ActuatorOutput Actuate(const Eigen::Vector3d& B_true_B_T, long long step_in_period) const {
    return actuators->Apply({law_output.T_c_B_Nm, allocation.m_B_Am2, allocation.tau_wheel_Nm}, body.wheel_momentum_Nms,
                            B_true_B_T, step_in_period);
  }

  /// The determination error at a control sample, after Sample (loops with `estimation`).
  void ObserveEstimate(const Eigen::Vector3d& w_true_B_rad_s, double illuminated_fraction) {
    Eigen::Matrix3d P;
    const bool has_P = estimator->Covariance(P);
    estimation->Observe(body.q_IB, measurement.R_BI_est, w_true_B_rad_s, measurement.w_BI_B_rad_s, has_P ? &P : nullptr,
                        illuminated_fraction);
  }

  /// The active flight mode's index (0 without modes).
  std::size_t mode() const { return modes ? modes->sequencer().active() : 0; }

  /// One log row (SI values in the slots of `columns`). `out`: this step's actuator outputs, or null
  /// at the final instant (nothing is applied after it: zeros). w_BO_B_rad_s: the body rate relative
  /// to the orbital frame, w_BI_B − R_BO w_OI_O [rad/s] (the caller has R_BO and the orbit's rate).
  /// T_sources_B_Nm: this step's torque of every disturbance source in kDisturbances' order (empty:
  /// zeros, as at the final instant). sun_B, ν: the true Sun direction in B and the illuminated
  /// fraction (read only with the Sun's columns).
  void Record(const LoopColumns& columns, double t_s, const Eigen::Vector3d& attitude_rad,
              const Eigen::Vector3d& B_true_B_T, const Eigen::Vector3d& w_BO_B_rad_s, const ActuatorOutput* out,
              double* row, std::span<const Eigen::Vector3d> T_sources_B_Nm = {},
              const Eigen::Vector3d& sun_B = kNoSunDirection, double illuminated_fraction = 1.0) const {
    const auto put3 = [row](std::size_t slot, const Eigen::Vector3d& v) {
      row[slot] = v.x();
      row[slot + 1] = v.y();
      row[slot + 2] = v.z();
    };
    row[columns.time] = t_s;
    put3(columns.attitude, attitude_rad);
    put3(columns.rate, body.w_BI_B_rad_s);
    put3(columns.T_c, law_output.T_c_B_Nm);
    put3(columns.T_applied, out ? out->tau_B_Nm : Eigen::Vector3d::Zero());
    row[columns.m_x] = out ? out->m_B_Am2.x() : 0.0;
    row[columns.m_z] = out ? out->m_B_Am2.z() : 0.0;
    // Without a wheel its columns keep their place (a log's first columns identify it) but say
    // "no value", as the ideal loop's field columns do.
    row[columns.tau_wheel] = !columns.wheel ? kNoValue : out ? out->tau_wheel_Nm : 0.0;
    row[columns.h_wheel] = columns.wheel ? body.wheel_momentum_Nms : kNoValue;
    put3(columns.B_used, measurement.B_used_B_T);
    put3(columns.B_true, B_true_B_T);
    if (columns.sensors) {
      row[columns.m_y] = out ? out->m_B_Am2.y() : 0.0;
      put3(columns.b_meas, measurement.b_meas_B_T);
      put3(columns.attitude_est, measurement.attitude_est_rad);
      row[columns.rods_on] = out ? out->rod_on_fraction : 0.0;
    }
    if (columns.sun) {
      put3(columns.sun_B, sun_B);
      row[columns.illuminated_fraction] = illuminated_fraction;
    }
    if (columns.estimation) {
      // Loops without a determining estimator (none here: the choice is per run) would leave zeros.
      const EstimationError e = estimation ? estimation->error : EstimationError{};
      put3(columns.attitude_error, e.attitude_B_rad);
      row[columns.error_angle] = e.angle_rad;
      put3(columns.rate_error, e.rate_B_rad_s);
      put3(columns.sigma3, e.sigma3_B_rad);
      row[columns.nees] = e.nees;
    }
    if (columns.disturbances) {
      for (std::size_t i = 0; i < kDisturbances.size(); ++i) {
        put3(columns.T_sources + 3 * i, T_sources_B_Nm.empty() ? Eigen::Vector3d::Zero() : T_sources_B_Nm[i]);
      }
    }
    const QuaternionWxyz q = ToScalarFirst(body.q_IB);
    for (std::size_t i = 0; i < q.size(); ++i) row[columns.q_IB + i] = q[i];
    put3(columns.w_BO, w_BO_B_rad_s);
    if (columns.mode) row[columns.mode_index] = static_cast<double>(mode());
  }
};

}  // namespace magsim
