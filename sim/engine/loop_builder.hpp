#pragma once
/// Builds the loops of a scenario from its configuration and the registries: sensors
/// (sensors/sensor_stage.hpp), estimators (estimation/attitude_estimator.hpp), control laws and
/// the mode switch (control/laws/law_registry.hpp, control/modes/flight_modes.hpp), allocation
/// methods (control/allocation/allocator.hpp) and actuators. The ideal loop is the same chain with
/// an identity allocation and actuators that apply T_c as it is.
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "dynamics/disturbances/disturbance.hpp"
#include "dynamics/rigid_body.hpp"
#include "environment/field_source.hpp"
#include "orbits/orbit_propagator.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/engine/loop.hpp"
#include "sim/engine/loop_environment.hpp"

namespace magsim {

/// What every loop is built from, resolved once per run.
struct LoopBuildContext {
  const ScenarioConfig& config;
  LoopEnvironment& environment;
  RigidBodyState initial_body;
  Eigen::Matrix3d inertia_kgm2;       ///< the scaled body inertia [kg·m²]
  double bdot_gain{0.0};              ///< the resolved B-dot gain (0 without one)
  double mean_motion_rad_s{0.0};      ///< at the epoch (flight modes only) [rad/s]
};

/// The initial body state of every loop (docs/conventions.md "Closed loop": attitude and rate
/// relative to O at t = 0). Calls orbit.At(0) once.
RigidBodyState InitialBodyState(const ScenarioConfig& config, OrbitPropagator& orbit);

/// The B-dot gain the bdot modes fly: bdot.gain, or for gain: avanzini_giulietti
/// k* = 2 n (1 + sin ξ_m) J_min (control/laws/bdot_gain.hpp) with n = sqrt(μ/a³), a from the epoch state
/// by vis-viva (the circular orbit's n exactly), and ξ_m between the orbit normal at the epoch and
/// the truth model's degree-1 dipole axis rotated to I at the epoch. NaN without a bdot mode or for
/// bang_bang (no gain). Calls orbit.At(0).
double ResolveBdotGain(const ScenarioConfig& config, OrbitPropagator& orbit, const Eigen::Matrix3d& inertia_kgm2,
                       const FieldSource& truth);

/// n = sqrt(μ/a³) with a from the epoch state by vis-viva [rad/s]. Calls orbit.At(0) once.
double EpochMeanMotion_rad_s(OrbitPropagator& orbit);

/// A disturbance stage that is on, with the index of its registry entry (kDisturbances).
struct DisturbanceStage {
  std::unique_ptr<Disturbance> stage;
  std::size_t source;  ///< index in kDisturbances (its log columns)
};

/// The disturbance stages the configuration turns on, in the registry's order (the order of the
/// sum), and the Sun in the environment when one of them reads it (SRP; Harris–Priester density).
/// Calls orbit.At(0) for harris_priester_exponent: by_inclination. Throws InputError.
std::vector<DisturbanceStage> MakeDisturbances(const ScenarioConfig& config, LoopEnvironment& environment,
                                               const Eigen::Matrix3d& inertia_kgm2);

/// Loop `index` of the configuration; registers its on-board model with the environment. Throws
/// InputError for unusable settings (limits, model files).
Loop MakeLoop(const LoopBuildContext& context, std::size_t index);

}  // namespace magsim
