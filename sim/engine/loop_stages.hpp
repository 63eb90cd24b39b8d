#pragma once
/// One loop of the closed loop as a chain of stages (ARCHITECTURE.md "per loop"), each chosen once at
/// setup from the configuration and talking through small value structs:
///   sensing     sensors/loop_sensors.hpp     true state → Measurement
///   control law control/control_law.hpp      Measurement, command → LawOutput (T_c and/or m_direct)
///   allocation  control/allocator.hpp        LawOutput, B_used_B → AllocationResult (none: ideal loop)
///   actuators   dynamics/actuator_stage.hpp  command, B_true_B → ActuatorOutput
///   plant       dynamics/rigid_body_batch.hpp all loops' bodies in one RK4 step (bit-identical to one each)
///   metrics     sim/engine/loop_metrics.hpp         truth and delivered outputs → LoopMetrics
/// The control law, allocation and sensing run at control samples; their outputs are held between
/// them (zero-order hold). To add a law or a flight-mode switch, implement ControlLaw and build it in
/// MakeLoopFromConfig; the step loop (closed_loop.cpp) does not change.
#include <memory>
#include <vector>

#include "control/allocator.hpp"
#include "control/control_law.hpp"
#include "control/flight_modes.hpp"
#include "control/pd_attitude_law.hpp"
#include "dynamics/actuator_stage.hpp"
#include "dynamics/rigid_body.hpp"
#include "sensors/loop_sensors.hpp"
#include "sim/engine/loop_environment.hpp"
#include "sim/engine/loop_metrics.hpp"
#include "sim/engine/scenario_config.hpp"

namespace magsim {

struct Loop {
  // Stages.
  std::unique_ptr<LoopSensors> sensors;
  std::unique_ptr<ControlLaw> law;
  std::unique_ptr<Allocator> allocator;     ///< null for an ideal loop (T_c applied directly)
  std::unique_ptr<ActuatorStage> actuators;
  MetricsRecorder metrics{0.0, 0.0};        ///< replaced by MakeLoopFromConfig
  /// The loop's on-board model field in I this step (LoopEnvironment); null: ideal or magnetometer loop.
  const Eigen::Vector3d* B_model_I{nullptr};
  bool rods_off_when_sampling{false};       ///< duty < 1: the magnetometer sees no rod field
  /// The law when the loop flies `modes` (sim/engine/loop_flight_modes.hpp), for the mode log column and
  /// the flown-mode list; null otherwise.
  const FlightModesLaw* modes{nullptr};

  // State.
  RigidBodyState body;
  Measurement measurement;                  ///< held from the last control sample
  LawOutput law_output;                     ///< held
  AllocationResult allocation;              ///< held
  Eigen::Vector3d m_delivered_B_Am2{Eigen::Vector3d::Zero()};  ///< last step's delivered dipole [A·m²]
  bool alive{true};
};

/// The initial body state of every loop (docs/CONVENTIONS.md "Closed loop": attitude and rate
/// relative to O at t = 0).
/// Calls orbit.At(0) once.
RigidBodyState InitialBodyState(const ScenarioConfig& config, OrbitPropagator& orbit);

/// The paper's PD attitude law of the configuration (section `controller`). Throws InputError for
/// bad gains or period.
std::unique_ptr<PdAttitudeLaw> MakePdAttitudeLaw(const ScenarioConfig& config);

/// Builds loop `index` of the configuration, starting from `initial_body`, and registers its on-board
/// model with `environment`. Throws InputError for unusable settings (bad gains, limits, model files).
Loop MakeLoopFromConfig(const ScenarioConfig& config, std::size_t index, LoopEnvironment& environment,
                        const RigidBodyState& initial_body);

}  // namespace magsim
