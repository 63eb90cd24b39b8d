#pragma once
/// The `magsim run` configuration: one struct per YAML section, SI units inside, and the loader
/// that validates every key (unknown keys rejected; errors name file:line:column, key and rule).
/// The README documents each key with one complete annotated example (configs/paper_maneuver.yaml).
#include <array>
#include <limits>
#include <string>
#include <vector>

#include <cstdint>

#include "control/allocator.hpp"
#include "control/pd_controller.hpp"
#include "dynamics/actuators.hpp"
#include "orbits/keplerian.hpp"
#include "orbits/orbit.hpp"
#include "orbits/tle.hpp"
#include "core/constants.hpp"
#include "core/time.hpp"
#include "sensors/loop_sensors.hpp"
#include "sim/engine/flight_mode_config.hpp"

namespace magsim {

inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();

/// Section `orbit`: its type and the parameters of that type (t = 0 at the epoch; inclination_rad is
/// the resolved value when sun_synchronous). For keplerian and tle orbits, altitude_m holds the
/// semi-major axis minus R_e and inclination_rad / raan_rad the epoch values: the reference radius and
/// inclination of the simplified dipole (paper Eq. 15, a circular-orbit model).
struct OrbitConfig : CircularOrbitParameters {
  bool sun_synchronous{false};         ///< inclination from J2 instead of inclination_deg
  std::string type{"circular"};        ///< circular | keplerian | tle
  KeplerianElements elements;          ///< keplerian: osculating elements at the epoch
  bool j2{true};                       ///< keplerian: point mass + J2 (false: point mass only)
  bool mean_anomaly_given{false};      ///< keplerian: mean_anomaly_deg was given (echo)
  double mean_anomaly_rad{0.0};        ///< keplerian: as given when mean_anomaly_given [rad]
  TwoLineElements tle;                 ///< tle: the element set flown
  std::string tle_where;               ///< tle: where the set came from (file:line or the key), for messages
  std::string tle_file;                ///< tle: tle_file as resolved ("" for inline lines)
  std::string tle_name;                ///< tle: tle_name ("" for inline lines)
};

struct SpacecraftConfig {              // section `spacecraft`
  std::array<double, 9> inertia_kgm2{30, 0, 0, 0, 40, 0, 0, 0, 20};  ///< row-major [kg·m²]
  double inertia_scale{1.0};            ///< multiplies inertia_kgm2 (Monte Carlo mass-property dispersion) [-]
  std::array<double, 3> initial_attitude_rad{0, 0, 0};  ///< roll, pitch, yaw of B relative to O [rad]
  std::array<double, 3> initial_rate_rad_s{0, 0, 0};    ///< w_BO_B [rad/s]
  double initial_wheel_momentum_Nms{0.0};               ///< [N·m·s]
};

struct ControllerConfig {              // section `controller`
  std::array<PdGains, 3> gains{};      ///< roll, pitch, yaw (keys P, D_s, N_rad_s)
  double control_period_s{0.0};        ///< 0 = the integration step; must be a multiple of it
  /// "measurement": the derivative path sees −(measured angle), so a command step gives no derivative
  /// kick; "error": the paper's C(s) on the error as drawn (kick P·D·N·Δcommand at each step).
  std::string derivative_on{"measurement"};
};

struct AttitudeCommand {               // one entry of `commands`
  double time_s{0.0};
  std::array<double, 3> angles_rad{0, 0, 0};  ///< roll, pitch, yaw of B relative to O [rad]
};

struct DisturbanceConfig {             // section `disturbances`
  bool gravity_gradient{false};
  std::array<double, 3> residual_dipole_Am2{0, 0, 0};  ///< body-fixed residual dipole [A·m²]
};

/// A field model: a coefficient file (name or path) and a truncation (kind, degree), or the
/// orbital-frame simplified dipole (paper Eq. 15).
struct FieldSpec {
  std::string model{"IGRF12"};
  std::string kind{"reference"};       ///< reference | centered_dipole | dipole | … | degree | simplified_dipole
  int degree{0};                       ///< for kind = degree
  bool operator==(const FieldSpec&) const = default;
};

struct LoopConfig {                    // one entry of `loops`
  std::string name;
  bool ideal{false};                   ///< actuation: ideal (T_c applied directly) or allocation
  FieldSpec model;                     ///< the on-board model used by the allocation
  bool field_from_magnetometer{false}; ///< `field: magnetometer`: allocate with the reading, not the model
};

struct MetricsConfig {                 // section `metrics`
  double settling_band_rad{0.1 * kPi / 180.0};   ///< |error| band for settling time [rad]
  double convergence_tolerance_rad{1.0 * kPi / 180.0};  ///< final |error| for "converged" [rad]
};

struct ScenarioConfig {
  std::string name;                    ///< configuration file stem
  std::string source_file;
  UtcTime epoch;
  double duration_s{12000.0};
  double step_s{0.5};
  double log_interval_s{1.0};          ///< output.log_interval_s; 0 = no per-loop CSV
  int log_digits{9};                   ///< output.log_digits: significant digits in the CSV logs (17 = lossless)
  OrbitConfig orbit;
  SpacecraftConfig spacecraft;
  ControllerConfig controller;
  std::vector<AttitudeCommand> commands;
  ActuatorLimits actuators;            ///< section `actuators` (rods.*, wheel.*)
  AllocationConfig allocation;         ///< section `allocation` (control/allocator.hpp)
  SensorsConfig sensors;               ///< section `sensors` (sensors/loop_sensors.hpp)
  std::uint64_t seed{0};               ///< `seed`: run seed of every noise stream
  DisturbanceConfig disturbances;
  FieldSpec truth;                     ///< field.truth: the "real" field of the simulation
  std::string data_dir;                ///< field.data_dir
  bool allow_outside_validity{false};  ///< field.allow_outside_validity
  std::vector<LoopConfig> loops;
  MetricsConfig metrics;
  FlightModesConfig flight;            ///< sections `modes`, `bdot`, `unloading` (flight_mode_config.hpp)
  std::string penalty_reference{"igrf"};  ///< penalty.reference: the loop the others are compared with

  /// Integration steps in the run, per control sample and per log sample: exact 64-bit integers
  /// (at most 2^53, checked on load; −1 for a value that is not a whole multiple of step_s).
  long long StepCount() const;
  long long StepsPerControlSample() const;
  long long StepsPerLogSample() const;
  /// True when the run models sensors or non-default rods (a magnetometer error, attitude noise, a
  /// `field: magnetometer` loop, rod axes other than x, z, quantization or duty cycling): the loop
  /// logs then carry the sensor columns. Otherwise the logs keep the paper configuration's columns.
  bool SensorColumns() const;
};

/// Loads and validates `path` with `--set` overrides applied first. Throws InputError.
ScenarioConfig LoadScenarioConfig(const std::string& path, const std::vector<std::string>& set_flags = {});

}  // namespace magsim
