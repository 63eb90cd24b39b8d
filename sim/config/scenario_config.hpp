#pragma once
/// The `magsim run` configuration: one struct per YAML section, SI inside, each described once by a
/// core/schema.hpp field list that the YAML loader (yaml_loader.hpp), the resolved-configuration
/// echoes (scenario.yaml, summary.json's `scenario`) and docs/configuration.md all read. Rules that
/// span sections are ScenarioConfig::Validate; model files, TLEs and the sun-synchronous inclination
/// are resolved after loading (LoadScenarioConfig).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "control/allocation/allocator.hpp"
#include "control/attitude_command.hpp"
#include "control/laws/bdot.hpp"
#include "control/laws/controller_config.hpp"
#include "control/laws/law_registry.hpp"
#include "control/laws/momentum_bias_sections.hpp"
#include "control/laws/quaternion_pd_section.hpp"
#include "control/laws/unloading.hpp"
#include "control/modes/mode_sequencer.hpp"
#include "core/constants.hpp"
#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/time.hpp"
#include "dynamics/actuators.hpp"
#include "dynamics/disturbances/disturbance_config.hpp"
#include "dynamics/disturbances/surfaces_config.hpp"
#include "dynamics/spacecraft_config.hpp"
#include "environment/environment_config.hpp"
#include "environment/field_spec.hpp"
#include "orbits/orbit_config.hpp"
#include "sensors/sensors_config.hpp"

namespace magsim {

inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();

enum class Actuation { kIdeal, kAllocation };
inline constexpr std::array<EnumName<Actuation>, 2> kActuationNames{
    {{Actuation::kIdeal, "ideal"}, {Actuation::kAllocation, "allocation"}}};

/// Where an allocation loop's flight software gets its field in body axes.
enum class LoopField { kModel, kMagnetometer };
inline constexpr std::array<EnumName<LoopField>, 2> kLoopFieldNames{
    {{LoopField::kModel, "model"}, {LoopField::kMagnetometer, "magnetometer"}}};

struct LoopConfig {                    // one entry of `loops`
  std::string name;
  Actuation actuation{Actuation::kAllocation};
  LoopField field{LoopField::kModel};
  FieldSpec model;                     ///< the on-board model used by the allocation

  bool ideal() const { return actuation == Actuation::kIdeal; }
  bool field_from_magnetometer() const { return !ideal() && field == LoopField::kMagnetometer; }

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(String("name", name).Word().Required().Rule("it names the CSV file").Doc("the loop's name (its log is <name>.csv)"));
    v(Enum("actuation", actuation, kActuationNames)
          .Doc("ideal: T_c applied directly (no field); allocation: rods and wheel from the loop's field"));
    v.When(actuation == Actuation::kAllocation, "actuation: allocation", [&] {
      v(Enum("field", field, kLoopFieldNames).Doc("the field the allocation uses: its on-board model or the magnetometer reading"));
      v.When(field == LoopField::kModel, "field: model", [&] {
        v(Section("model", model).Required("an allocation loop needs its on-board field model {model, kind}")
              .Doc("the on-board field model"));
      });
    });
  }
};

struct MetricsConfig {                 // section `metrics`
  double settling_band_rad{0.1 * kDegToRad};            ///< |error| band for settling time [rad]
  double convergence_tolerance_rad{1.0 * kDegToRad};    ///< pointing-error tolerance of settle time and "converged" [rad]
  double max_rate_rad_s{360.0 * kDegToRad};             ///< |w_BI_B| beyond which a loop stops (rate_bound) [rad/s]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(Number("settling_band_deg", settling_band_rad).Unit(units::kDegrees).In(Range{0.0, 180.0, true, false, false})
          .Doc("settling time: the last exit from this band on every axis"));
    v(Number("convergence_tolerance_deg", convergence_tolerance_rad).Unit(units::kDegrees).In(Range{0.0, 180.0, true, false, false})
          .Doc("pointing tolerance: settle time, time in tolerance and converged (= settled) use it"));
    v(Number("max_rate_deg_s", max_rate_rad_s).Unit(units::kDegreesPerSecond).In(Range::PositiveOrUnlimited())
          .Doc("a loop whose |w_BI_B| exceeds this stops with status rate_bound (.inf: only the non-finite guard)"));
  }
};

/// Sections `modes`, `bdot`, `unloading`. Without `modes` a run flies the paper's single PD mode.
struct FlightModesConfig {
  std::vector<ModeSpec> modes;         ///< flown in order; empty = one PD mode
  std::optional<BdotConfig> bdot;      ///< the law of the bdot modes
  std::optional<UnloadingParameters> unloading;  ///< added in pointing modes when present
  bool HasBdot() const;
};

/// Section `spacecraft`: the mass properties and initial state (dynamics/spacecraft_config.hpp) and
/// the outer surface of the surface-force disturbances (dynamics/disturbances/surfaces_config.hpp).
struct SpacecraftSection : SpacecraftConfig {
  SurfacesConfig surface;

  template <class V>
  void Describe(V& v) {
    SpacecraftConfig::Describe(v);
    surface.Describe(v);
  }
  void Validate(const schema::Checker& check) const {
    SpacecraftConfig::Validate(check);
    surface.Validate(check);
  }
};

/// Section `controller`: the paper's PD gains and the control period (controller_config.hpp), and
/// the pointing law a run without `modes` flies (`law`, default the paper's pd; absent from the echo
/// unless given, so the paper's configurations echo as before).
struct ControllerSection : ControllerConfig {
  const ControlLawEntry* law{&LawNamed("pd")};
  bool law_given{false};

  template <class V>
  void Describe(V& v) {
    ControllerConfig::Describe(v);
    v(schema::Choice("law", law, kControlLaws).Given(&law_given)
          .Doc("the pointing law of a run without modes (and of the implicit mode of `unloading` alone): pd, quaternion_pd or momentum_bias"));
  }
};

struct ScenarioConfig {
  std::string name;                    ///< configuration file stem (names the default output directory)
  std::string source_file;             ///< the configuration file as given
  UtcTime epoch;
  std::string epoch_text;              ///< as written
  double duration_s{12000.0};
  double step_s{0.5};
  std::uint64_t seed{0};               ///< run seed of every noise stream
  OrbitConfig orbit;
  SpacecraftSection spacecraft;
  ControllerSection controller;
  QuaternionPdSection quaternion_pd;   ///< the quaternion_pd law's gains and target (used when a law is quaternion_pd)
  SpinUpSection spin_up;               ///< the spin_up law's bias, gain and torque limit (used when a mode flies spin_up)
  MomentumBiasSection momentum_bias;   ///< the momentum_bias law's bias and gains (used when a law is momentum_bias)
  std::vector<AttitudeCommand> commands;
  ActuatorLimits actuators;
  AllocationConfig allocation;
  SensorsConfig sensors;
  DisturbanceConfig disturbances;
  FieldConfig field;
  EnvironmentConfig environment;       ///< shadow model (and, with the stages that need it, the Sun)
  std::vector<LoopConfig> loops;
  FlightModesConfig flight;
  std::string penalty_reference{"igrf"};  ///< penalty.reference: the loop the others are compared with
  bool penalty_reference_given{false};
  double log_interval_s{1.0};          ///< output.log_interval_s; 0 = no per-loop CSV [s]
  int log_digits{9};                   ///< output.log_digits (17 = lossless)
  MetricsConfig metrics;

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Time("epoch", epoch, epoch_text).Required().Doc("UTC start of the run"));
    v(Number("duration_s", duration_s).Unit(units::kSeconds).In(Range::LeftOpen(0, 1e8)).Required()
          .Doc("run length; a whole number of steps (at most 2^53)"));
    v(Number("step_s", step_s).Unit(units::kSeconds).In(Range::LeftOpen(0, 60)).Required().Doc("fixed RK4 step"));
    v(Unsigned64("seed", seed).Doc("run seed of every noise stream (magsim mc passes each run's seed)"));
    v(Section("orbit", orbit));
    v(Section("spacecraft", spacecraft));
    v(Section("controller", controller).Required());
    v(List("commands", commands).MinSize(1).Rule("needs at least one entry {time_s, roll_deg, pitch_deg, yaw_deg}")
          .Doc("the commanded attitude schedule"));
    v(Section("actuators", actuators));
    v(Section("allocation", allocation));
    v(Section("sensors", sensors));
    v(Section("disturbances", disturbances));
    v(Section("field", field));
    v(Section("environment", environment));
    v(List("loops", loops).MinSize(1).Rule("needs at least one loop {name, actuation, model}")
          .Doc("the loops flown side by side"));
    v(List("modes", flight.modes).Doc("flight modes flown in order by every loop; absent = one pd mode"));
    v.When(flight.HasBdot(), "a mode with law: bdot or spin_up", [&] {
      v(OptionalSection("bdot", flight.bdot).Doc("the B-dot law; required when a mode has law: bdot or spin_up"));
    });
    v(OptionalSection("unloading", flight.unloading).Doc("wheel-momentum unloading in pointing modes"));
    v.When(FliesLaw("quaternion_pd"), "controller.law or a mode with law: quaternion_pd", [&] {
      v(Section("quaternion_pd", quaternion_pd).Doc("the large-angle quaternion-feedback law's gains and target"));
    });
    v.When(FliesLaw("spin_up"), "a mode with law: spin_up", [&] {
      v(Section("spin_up", spin_up).Doc("the wheel spin-up to the bias momentum (B-dot from section `bdot` alongside)"));
    });
    v.When(FliesLaw("momentum_bias"), "controller.law or a mode with law: momentum_bias", [&] {
      v(Section("momentum_bias", momentum_bias).Doc("the pitch-momentum-bias pointing law's bias and gains"));
    });
    v.Group("penalty", "", [&] {
      v(String("reference", penalty_reference).Given(&penalty_reference_given)
            .Doc("the allocation loop every other allocation loop is compared with (default igrf)"));
    });
    v.Group("output", "", [&] {
      v(Number("log_interval_s", log_interval_s).Unit(units::kSeconds).In(Range{0.0})
            .Doc("CSV log interval; 0 = no logs; a whole multiple of step_s"));
      v(Integer("log_digits", log_digits).In(1, 17).Doc("significant digits of the CSV numbers (17 = lossless)"));
    });
    v(Section("metrics", metrics));
  }
  /// The rules between sections (multiples of the step, command order, loop names, modes, bdot,
  /// unloading, allocation against the rods).
  void Validate(const schema::Checker& check) const;

  /// Integration steps in the run, per control sample and per log sample: exact 64-bit integers
  /// (at most 2^53, checked on load; −1 for a value that is not a whole multiple of step_s).
  long long StepCount() const;
  long long StepsPerControlSample() const;
  long long StepsPerLogSample() const;
  double ControlPeriod_s() const { return step_s * static_cast<double>(StepsPerControlSample()); }
  /// True when the run models sensors or non-default rods (a magnetometer error, attitude noise, a
  /// `field: magnetometer` loop, rod axes other than x, z, quantization or duty cycling): the loop
  /// logs then carry the sensor columns. Otherwise the logs keep the paper configuration's columns.
  bool SensorColumns() const;
  /// True when the configuration flies flight modes (`modes` or `unloading` given).
  bool FliesFlightModes() const { return !flight.modes.empty() || flight.unloading.has_value(); }
  /// True when some loop flies the law `name`: a mode's law, or controller.law without modes.
  bool FliesLaw(std::string_view name) const;
};

/// Loads and validates `path` with `--set` overrides applied first, then resolves the orbit and
/// the model files. Throws InputError.
ScenarioConfig LoadScenarioConfig(const std::string& path, const std::vector<std::string>& set_flags = {});

/// Where a configuration document came from, for messages and the echoes.
struct ScenarioSource {
  std::string file;      ///< names the document in messages and summary.json's config_file
  std::string name;      ///< ScenarioConfig::name (the default output directory's name)
  std::string base_dir;  ///< relative paths in the document are taken from here ("": the working directory)
};
/// LoadScenarioConfig's path for a document already in memory (the Python module builds it from a
/// dict): `root` is a map of sections. Nodes without a position (not parsed from text) are named by
/// `source.file` and their dotted key only.
ScenarioConfig LoadScenarioConfigFromNode(YAML::Node root, const ScenarioSource& source,
                                          const std::vector<std::string>& set_flags = {});

/// The resolved configuration as YAML (every key, defaults included): `magsim run` of this text
/// reproduces the run.
std::string ScenarioYaml(const ScenarioConfig& config);

/// docs/configuration.md: the reference of every key (`magsim config-reference`).
std::string ConfigurationReference();

}  // namespace magsim
