#include "scenario_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "core/input_error.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "sim/config/markdown_doc.hpp"
#include "sim/config/yaml_echo.hpp"
#include "sim/config/yaml_loader.hpp"
#include "sim/io/yaml_reader.hpp"

namespace magsim {
namespace {

// Most steps one count may hold: every integer up to 2^53 is a double, so n·step is then computed
// from an exact n, and the count fits a long long with room to spare.
constexpr double kMaxStepCount = 9007199254740992.0;  // 2^53

// n = x / step as an exact integer, or -1 when x is not a whole multiple of step or n > 2^53. The
// tolerance is a billionth of a step plus the rounding of x itself (a few ulps), never a fraction
// of x: 2147483648.7 s is not 4294967297 steps of 0.5 s.
long long Multiple(double x, double step) {
  const double n = std::round(x / step);
  if (!(n >= 0.0 && n <= kMaxStepCount)) return -1;
  const double tolerance = 1e-9 * step + 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(x);
  return std::fabs(n * step - x) <= tolerance ? static_cast<long long>(n) : -1;
}

// Durations of modes must fall on control samples, so that a mode exits on an exact tick.
bool OnSampleGrid(double x, double period) {
  const double n = std::round(x / period);
  return std::fabs(n * period - x) <= 1e-9 * std::max(1.0, std::fabs(x));
}

std::string Index(const char* list, std::size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

void ValidateModes(const ScenarioConfig& c, const schema::Checker& check) {
  const FlightModesConfig& f = c.flight;
  const double period_s = c.ControlPeriod_s();
  const std::string period_rule = "must be a whole multiple of the control period (" + std::to_string(period_s) + " s)";
  for (std::size_t i = 0; i < f.modes.size(); ++i) {
    const ModeSpec& m = f.modes[i];
    const std::string at = Index("modes", i);
    for (std::size_t j = 0; j < i; ++j) check.Require(f.modes[j].name != m.name, at + ".name", "must be unique");
    const bool last = i + 1 == f.modes.size();
    if (last && m.exit) check.Fail(at + ".exit", "the last mode never ends: remove its exit");
    if (last && m.max_duration_given) check.Fail(at + ".max_duration_s", "the last mode never ends: remove its max_duration_s");
    if (!last && !m.exit && !m.max_duration_given) {
      check.Fail(at + ".exit", "every mode but the last needs exit {rate_below_deg_s, for_s, frame} and/or max_duration_s");
    }
    if (m.exit) {
      check.Require(OnSampleGrid(m.exit->hold_s(), period_s), at + ".exit." + m.exit->hold_key(), period_rule);
      // The wheel's target is the spin-up's bias: the exit belongs to a spin_up mode.
      if (m.exit->wheel_at_bias) {
        check.Require(m.law->name == "spin_up", at + ".exit.wheel_at_bias",
                      "ends a spin-up: the mode's law must be spin_up (its target is spin_up.bias_momentum_Nms)");
      }
    }
    if (m.max_duration_given) check.Require(OnSampleGrid(m.max_duration_s, period_s), at + ".max_duration_s", period_rule);
  }
  check.Require(c.controller.law->role == LawRole::kPointing, "controller.law",
                "must be a pointing law (pd, quaternion_pd or momentum_bias); detumbling laws fly in `modes`");
  if (c.controller.law_given && !f.modes.empty()) {
    check.Fail("controller.law", "applies only to a run without `modes` (each mode names its own law)");
  }
  if (f.bdot && !f.HasBdot()) check.Fail("bdot", "is used only by modes with law: bdot or spin_up, and there are none");
  if (!f.bdot && f.HasBdot()) check.Fail("bdot", "a mode has law: bdot or spin_up: give bdot {variant, gain}");
  if (f.bdot) {
    const BdotConfig& b = *f.bdot;
    if (b.variant == BdotVariant::kBangBang) {
      bool finite = true;  // on every rod axis: bang_bang commands ± the limit there
      for (int i = 0; i < 3; ++i) {
        finite = finite && (!c.actuators.rod_axes[i] || std::isfinite(c.actuators.max_rod_dipole_Am2[i]));
      }
      check.Require(finite, "bdot.variant", "bang_bang needs a finite actuators.rods.max_dipole_Am2 (it commands ± that limit)");
    } else if (b.gain_avanzini_giulietti) {
      check.Require(b.variant == BdotVariant::kNormalized, "bdot.gain",
                    "avanzini_giulietti is the normalized variant's gain k* (use a number for classic)");
    }
  }
  if (f.unloading) {
    const UnloadingParameters& u = *f.unloading;
    check.Require(std::fabs(u.target_momentum_Nms) <= std::min(1e6, c.actuators.max_wheel_momentum_Nms),
                  "unloading.target_momentum_Nms", "must be finite and within ±actuators.wheel.max_momentum_Nms (and ±1e6)");
    if (u.method == UnloadingMethod::kPitchOffset) {
      // The law's lever is the plant's gravity-gradient pitch torque 3n²(I_x − I_z) (control/laws/unloading.hpp).
      const std::array<double, 9>& I = c.spacecraft.inertia_kgm2;
      check.Require(c.disturbances.gravity_gradient, "unloading.method",
                    "pitch_offset unloads through the gravity-gradient pitch torque: needs disturbances.gravity_gradient: true");
      check.Require(std::fabs(I[0] - I[8]) >= 1e-3 * std::max(I[0], I[8]), "unloading.method",
                    "pitch_offset needs I_x and I_z to differ by at least 0.1 % (its lever is 3n²(I_x − I_z))");
    }
  }
}

// The momentum-bias laws against the spacecraft: a wheel that holds the bias and is commanded, the
// same bias in both sections, and the nutation-damping gain condition of momentum_bias.hpp.
void ValidateMomentumBias(const ScenarioConfig& c, const schema::Checker& check) {
  const bool spin_up = c.FliesLaw("spin_up");
  const bool bias = c.FliesLaw("momentum_bias");
  if (!spin_up && !bias) return;
  const char* const law = spin_up ? "spin_up" : "momentum_bias";
  const std::string bias_key = std::string(law) + ".bias_momentum_Nms";
  check.Require(c.actuators.wheel, "actuators.wheel.present", std::string("must be true: ") + law + " needs the wheel on y_B");
  check.Require(c.allocation.method->uses_wheel, "allocation.method",
                std::string("must command the wheel (eq24, least_squares or cross_product) for ") + law);
  const double h_b = spin_up ? c.spin_up.bias_momentum_Nms : c.momentum_bias.bias_momentum_Nms;
  check.Require(std::fabs(h_b) <= c.actuators.max_wheel_momentum_Nms, bias_key,
                "must be within actuators.wheel.max_momentum_Nms");
  if (spin_up && bias) {
    check.Require(c.momentum_bias.bias_momentum_Nms == c.spin_up.bias_momentum_Nms, "momentum_bias.bias_momentum_Nms",
                  "must equal spin_up.bias_momentum_Nms (the pointing law assumes the bias the spin-up reaches)");
  }
  if (bias && c.momentum_bias.precession_rate_1_s > 0.0) {
    // d > 2σ I_x I_z / (I_x + I_z): otherwise the cross-fed roll/yaw terms pump the nutation faster
    // than the rate terms damp it (momentum_bias.hpp, design rates).
    const std::array<double, 9>& I = c.spacecraft.inertia_kgm2;
    const double d_min = 2.0 * c.momentum_bias.precession_rate_1_s * I[0] * I[8] / (I[0] + I[8]);
    check.Require(c.momentum_bias.nutation_damping_Nms_rad > d_min, "momentum_bias.nutation_damping_Nms_rad",
                  "must exceed 2 σ I_x I_z / (I_x + I_z) = " + schema::NumberText(d_min) +
                      " N·m·s/rad (the nutation is pumped otherwise)");
  }
}

// The coefficient file of `spec` is found and read at load, not first when the run starts, so that an
// unknown name and a degree above the file's maximum are reported at the key that asks for them.
void ResolveModel(const FieldSpec& spec, const std::string& data_dir, const std::string& at, const schema::Checker& check) {
  if (spec.kind == FieldModelKind::kSimplifiedDipole) return;
  std::shared_ptr<const CoefficientModel> model;
  try {
    model = LoadModel(spec.model, data_dir);
  } catch (const InputError& e) {
    check.Fail(at + ".model", e.what());
  }
  if (spec.kind == FieldModelKind::kReference) return;
  const FieldKind kind = HarmonicKind(spec.kind);
  const int wanted = kind == FieldKind::kDegree ? spec.degree : TruncationDegree(kind, 1, kMaxDegree);
  check.Require(wanted <= model->max_degree(), at + (kind == FieldKind::kDegree ? ".degree" : ".kind"),
                "needs degree " + std::to_string(wanted) + ", above the maximum degree " +
                    std::to_string(model->max_degree()) + " of " + ClipForMessage(model->source_path()));
}

}  // namespace

bool FlightModesConfig::HasBdot() const {
  for (const ModeSpec& m : modes) {
    if (m.law->role == LawRole::kDetumble) return true;
  }
  return false;
}

bool ScenarioConfig::FliesLaw(std::string_view name) const {
  if (flight.modes.empty()) return controller.law->name == name;
  for (const ModeSpec& m : flight.modes) {
    if (m.law->name == name) return true;
  }
  return false;
}

long long ScenarioConfig::StepCount() const { return Multiple(duration_s, step_s); }
long long ScenarioConfig::StepsPerControlSample() const {
  return Multiple(controller.control_period_s > 0 ? controller.control_period_s : step_s, step_s);
}
long long ScenarioConfig::StepsPerLogSample() const { return log_interval_s > 0 ? Multiple(log_interval_s, step_s) : 0; }

bool ScenarioConfig::SensorColumns() const {
  bool magnetometer_loop = false;
  for (const auto& loop : loops) magnetometer_loop = magnetometer_loop || loop.field_from_magnetometer();
  const ActuatorLimits rods_default;
  return magnetometer_loop || !sensors.magnetometer.Ideal() || sensors.attitude.noise_rad > 0.0 ||
         actuators.rod_axes != rods_default.rod_axes || actuators.rod_resolution_Am2 > 0.0 ||
         actuators.rod_duty_cycle < 1.0;
}

namespace {

// A sensor stage runs at control samples: its own period is the control period (0) or a whole
// multiple of it.
bool WholeMultipleOfControlPeriod(double period_s, double control_period_s) {
  if (period_s == 0.0) return true;
  const double n = std::round(period_s / control_period_s);
  return n >= 1.0 && std::fabs(period_s - n * control_period_s) <= 1e-9 * period_s;
}

void ValidateDetermination(const ScenarioConfig& c, const schema::Checker& check) {
  const double control_s = c.ControlPeriod_s();
  if (c.sensors.gyro) {
    check.Require(WholeMultipleOfControlPeriod(c.sensors.gyro->sample_period_s, control_s), "sensors.gyro.sample_period_s",
                  "must be 0 (= the control period) or a whole multiple of the control period");
  }
  if (c.sensors.sun_sensor) {
    check.Require(WholeMultipleOfControlPeriod(c.sensors.sun_sensor->sample_period_s, control_s),
                  "sensors.sun_sensor.sample_period_s",
                  "must be 0 (= the control period) or a whole multiple of the control period");
  }
  const EstimatorKind e = c.sensors.attitude.estimator;
  if (c.sensors.attitude.DeterminesFromVectors() && c.sensors.attitude.magnetometer_sigma_from_noise) {
    check.Require(c.sensors.magnetometer.noise_T > 0.0, "sensors.attitude.magnetometer_sigma_deg",
                  "from_noise needs sensors.magnetometer.noise_nT > 0");
  }
  if (e == EstimatorKind::kTriad || e == EstimatorKind::kQuest) {
    check.Require(c.sensors.sun_sensor.has_value(), "sensors.attitude.estimator",
                  "triad and quest need two vectors: configure sensors.sun_sensor (mekf runs on the magnetometer alone)");
  }
}

}  // namespace

void ScenarioConfig::Validate(const schema::Checker& check) const {
  check.Require(StepCount() > 0, "duration_s", "must be a whole multiple of step_s");
  check.Require(StepsPerControlSample() > 0, "controller.control_period_s",
                "must be 0 (= step_s) or a positive whole multiple of step_s");
  for (std::size_t i = 0; i < commands.size(); ++i) {
    check.Require(i == 0 || commands[i].time_s > commands[i - 1].time_s, Index("commands", i) + ".time_s",
                  "must be ≥ 0 and increase from entry to entry");
  }
  if (allocation.method->needs_xz_rods) {
    check.Require(actuators.rod_axes[0] && actuators.rod_axes[2], "allocation.method",
                  "eq24 and least_squares need rods on x and z (actuators.rods.axes); cross_product takes any");
  }
  check.Require(field.truth.kind != FieldModelKind::kSimplifiedDipole, "field.truth.kind",
                "the truth must be a coefficient model (simplified_dipole is an on-board model only)");
  for (std::size_t i = 0; i < loops.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) check.Require(loops[j].name != loops[i].name, Index("loops", i) + ".name", "must be unique");
  }
  if (penalty_reference_given) {
    const auto reference = std::find_if(loops.begin(), loops.end(), [&](const LoopConfig& l) { return l.name == penalty_reference; });
    check.Require(reference != loops.end(), "penalty.reference", "must name one of the loops");
    check.Require(!reference->ideal(), "penalty.reference", "must be an allocation loop (the ideal loop has no field)");
  }
  const char* const no_surface = "needs the spacecraft's outer surface: give spacecraft.surfaces or spacecraft.box";
  check.Require(!disturbances.aerodynamic || spacecraft.surface.HasFacets(), "disturbances.aerodynamic", no_surface);
  check.Require(!disturbances.solar_radiation || spacecraft.surface.HasFacets(), "disturbances.solar_radiation", no_surface);
  check.Require(log_interval_s == 0.0 || StepsPerLogSample() > 0, "output.log_interval_s",
                "must be 0 (no logs) or a positive whole multiple of step_s");
  if (!actuators.wheel) {  // a magnetorquer-only spacecraft: nothing may command the wheel
    check.Require(!allocation.method->uses_wheel, "allocation.method",
                  "a spacecraft without a wheel (actuators.wheel.present: false) needs perpendicular: the other methods "
                  "close the y torque with the wheel");
    check.Require(!flight.unloading, "unloading", "there is no wheel to unload (actuators.wheel.present: false)");
    check.Require(spacecraft.initial_wheel_momentum_Nms == 0.0, "spacecraft.initial_wheel_momentum_Nms",
                  "must be 0 without a wheel (actuators.wheel.present: false)");
  }
  ValidateModes(*this, check);
  ValidateMomentumBias(*this, check);
  ValidateDetermination(*this, check);
}

ScenarioConfig LoadScenarioConfig(const std::string& path, const std::vector<std::string>& set_flags) {
  const std::filesystem::path p(path);
  return LoadScenarioConfigFromNode(ParseYamlConfiguration(ReadConfigText(path), path),
                                    {path, p.stem().string(), p.parent_path().string()}, set_flags);
}

ScenarioConfig LoadScenarioConfigFromNode(YAML::Node root, const ScenarioSource& from,
                                          const std::vector<std::string>& set_flags) {
  auto source = std::make_shared<YamlSource>();
  source->file = ClipForMessage(from.file);
  ApplyOverrides(root, set_flags, *source);
  YamlReader reader(root, "", source);
  ScenarioConfig c;
  c.source_file = from.file;
  c.name = from.name;
  config::YamlLoader loader(reader, from.base_dir);
  loader.Load(c);
  // Resolution: what the keys imply (the orbit's derived elements and its TLE, the model files).
  const config::YamlChecker at_root(loader.reader());
  {
    const YamlReader orbit = loader.reader().Section("orbit");
    c.orbit.Resolve(config::YamlChecker(orbit), c.epoch, c.duration_s);
  }
  ResolveModel(c.field.truth, c.field.data_dir, "field.truth", at_root);
  for (std::size_t i = 0; i < c.loops.size(); ++i) {
    if (c.loops[i].ideal() || c.loops[i].field_from_magnetometer()) continue;
    ResolveModel(c.loops[i].model, c.field.data_dir, Index("loops", i) + ".model", at_root);
  }
  return c;
}

std::string ScenarioYaml(const ScenarioConfig& config) {
  ScenarioConfig copy = config;  // Describe takes the fields by reference; the echo only reads them
  return "# The resolved configuration of this run (every key, defaults included): `magsim run` of this\n"
         "# file reproduces it.\n" +
         config::YamlEcho::Of(copy);
}

std::string ConfigurationReference() {
  return "# Configuration reference\n\n"
         "Generated from the field lists in the code (`magsim config-reference`); every key of a `magsim run`\n"
         "scenario, with its default, the values it accepts and what it means. Numbers are in the unit the key\n"
         "names; `.inf` means no limit. Keys marked \"(with …)\" apply only in that case; a key of another case is\n"
         "an error naming the case. Unknown keys are errors.\n\n" +
         config::MarkdownDoc::Table(config::MarkdownDoc::RowsOf<ScenarioConfig>());
}

}  // namespace magsim
