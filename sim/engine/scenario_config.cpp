#include "scenario_config.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "orbits/keplerian.hpp"
#include "orbits/orbit.hpp"
#include "orbits/orbit_propagator.hpp"
#include "dynamics/rigid_body.hpp"
#include "orbits/sgp4.hpp"
#include "orbits/tle.hpp"
#include "core/constants.hpp"
#include "fieldmodels/field_model.hpp"
#include "core/input_error.hpp"
#include "fieldmodels/model_catalog.hpp"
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

std::array<double, 3> Radians(const std::array<double, 3>& deg) {
  return {deg[0] * kDegToRad, deg[1] * kDegToRad, deg[2] * kDegToRad};
}

// The model file is found and read here, not first when the run starts, so that an unknown name and
// a degree above the file's maximum are reported at the key that asks for them.
FieldSpec ReadFieldSpec(YamlReader r, bool allow_simplified, const std::string& data_dir) {
  FieldSpec f;
  f.model = r.String("model", f.model);
  std::vector<std::string> kinds = FieldKindNames();
  if (allow_simplified) kinds.push_back("simplified_dipole");
  f.kind = r.Choice("kind", f.kind, kinds);
  f.degree = r.Integer("degree", 0);
  if (f.kind == "degree") r.Require(f.degree >= 1 && f.degree <= kMaxDegree, "degree",
                                  "must be between 1 and " + std::to_string(kMaxDegree));
  if (f.kind != "degree" && r.Has("degree")) r.Fail("degree", "only allowed with kind: degree");
  if (f.kind != "simplified_dipole") {
    std::shared_ptr<const CoefficientModel> model;
    try {
      model = LoadModel(f.model, data_dir);
    } catch (const InputError& e) {
      r.Fail("model", e.what());
    }
    const FieldKind kind = ParseFieldKind(f.kind, "kind");
    if (kind != FieldKind::kReference) {
      const int wanted = kind == FieldKind::kDegree ? f.degree : TruncationDegree(kind, 1, kMaxDegree);
      r.Require(wanted <= model->max_degree(), kind == FieldKind::kDegree ? "degree" : "kind",
                "needs degree " + std::to_string(wanted) + ", above the maximum degree " +
                    std::to_string(model->max_degree()) + " of " + ClipForMessage(model->source_path()));
    }
  }
  r.RejectUnknownKeys();
  return f;
}

// Gains above 10⁶ are no attitude controller; the bound also keeps P·D·N·Δangle (the derivative kick)
// below 10¹⁹ N·m, so no command or effort integral can overflow to inf.
constexpr double kMaxGain = 1e6;

PdGains ReadGains(YamlReader r) {
  PdGains g;
  g.P = r.RequiredNumber("P");
  g.D_s = r.RequiredNumber("D_s");
  g.N_rad_s = r.Number("N_rad_s", 1.0);
  r.Require(g.P >= 0.0 && g.P <= kMaxGain, "P", "must be within [0, 1e6] N·m/rad");
  r.Require(g.D_s >= 0.0 && g.D_s <= kMaxGain, "D_s", "must be within [0, 1e6] s");
  r.Require(g.N_rad_s > 0.0 && g.N_rad_s <= kMaxGain, "N_rad_s", "must be within (0, 1e6] rad/s");
  r.RejectUnknownKeys();
  return g;
}

// inclination_deg in [0, 180], or sun_synchronous: true and the inclination `sun_synchronous_rad()`
// returns (the two conflict).
template <class SunSynchronousInclination>
double ReadInclination_rad(YamlReader& r, bool& sun_synchronous, SunSynchronousInclination sun_synchronous_rad) {
  sun_synchronous = r.Bool("sun_synchronous", false);
  if (sun_synchronous) {
    if (r.Has("inclination_deg")) {
      r.Fail("inclination_deg", "conflicts with sun_synchronous: true (set sun_synchronous: false to choose it)");
    }
    return sun_synchronous_rad();
  }
  const double inc = r.RequiredNumber("inclination_deg");
  r.Require(inc >= 0.0 && inc <= 180.0, "inclination_deg", "must be within [0, 180]");
  return inc * kDegToRad;
}

void ReadCircularOrbit(YamlReader& r, OrbitConfig& o) {
  const double altitude_km = r.RequiredNumber("altitude_km");
  r.Require(std::isfinite(altitude_km) && altitude_km > 100.0 && altitude_km < 40000.0, "altitude_km",
            "must be between 100 and 40000 km");
  o.altitude_m = altitude_km * 1000.0;
  // cos i = −(2π/year)/(1.5 n J2 (R/a)²) reaches −1 near 5980 km: above it J2 cannot turn the node
  // once a year.
  o.inclination_rad = ReadInclination_rad(r, o.sun_synchronous, [&] {
    try {
      return SunSynchronousInclination_rad(o.altitude_m);
    } catch (const InputError&) {
      r.Fail("altitude_km", "no sun-synchronous circular orbit exists at this altitude (the J2 node drift is too "
                            "weak); lower it or set sun_synchronous: false");
    }
  });
  const double raan = r.Number("raan_deg", 0.0), u = r.Number("arg_latitude_deg", 0.0);
  r.Require(std::isfinite(raan), "raan_deg", "must be finite");
  r.Require(std::isfinite(u), "arg_latitude_deg", "must be finite");
  o.raan_rad = raan * kDegToRad;
  o.arg_latitude_rad = u * kDegToRad;
  o.j2_raan_drift = r.Bool("j2_raan_drift", false);
}

// orbit.type: keplerian. Ranges: 0 ≤ e ≤ 0.9, perigee altitude 100–40000 km, angles finite.
void ReadKeplerianOrbit(YamlReader& r, OrbitConfig& o) {
  KeplerianElements& k = o.elements;
  k.eccentricity = r.Number("eccentricity", 0.0);
  r.Require(std::isfinite(k.eccentricity) && k.eccentricity >= 0.0 && k.eccentricity <= 0.9, "eccentricity",
            "must be within [0, 0.9]");
  const bool has_a = r.Has("semi_major_axis_km"), has_altitude = r.Has("altitude_km");
  if (has_a == has_altitude) {
    r.Fail(has_a ? "altitude_km" : "semi_major_axis_km",
           "give exactly one of semi_major_axis_km and altitude_km (of perigee) for a keplerian orbit");
  }
  if (has_a) {
    const double a_km = r.RequiredNumber("semi_major_axis_km");
    k.semi_major_axis_m = a_km * 1000.0;
    const double perigee_km = (k.semi_major_axis_m * (1.0 - k.eccentricity) - kOrbitReferenceRadius_m) / 1000.0;
    r.Require(std::isfinite(a_km) && perigee_km > 100.0 && perigee_km < 40000.0, "semi_major_axis_km",
              "the perigee altitude a (1 - e) - 6378.137 km must be between 100 and 40000 km");
  } else {
    const double perigee_km = r.RequiredNumber("altitude_km");
    r.Require(std::isfinite(perigee_km) && perigee_km > 100.0 && perigee_km < 40000.0, "altitude_km",
              "perigee altitude must be between 100 and 40000 km");
    k.semi_major_axis_m = (kOrbitReferenceRadius_m + perigee_km * 1000.0) / (1.0 - k.eccentricity);
  }
  k.inclination_rad = ReadInclination_rad(r, o.sun_synchronous, [&] {
    try {
      return SunSynchronousInclinationOfElements_rad(k.semi_major_axis_m, k.eccentricity);
    } catch (const InputError& e) {
      r.Fail("sun_synchronous", e.what());
    }
  });
  const double raan = r.Number("raan_deg", 0.0), argp = r.Number("arg_perigee_deg", 0.0);
  r.Require(std::isfinite(raan), "raan_deg", "must be finite");
  r.Require(std::isfinite(argp), "arg_perigee_deg", "must be finite");
  k.raan_rad = raan * kDegToRad;
  k.arg_perigee_rad = argp * kDegToRad;
  if (r.Has("true_anomaly_deg") && r.Has("mean_anomaly_deg")) {
    r.Fail("mean_anomaly_deg", "conflicts with true_anomaly_deg (give one anomaly)");
  }
  o.mean_anomaly_given = r.Has("mean_anomaly_deg");
  if (o.mean_anomaly_given) {
    const double M = r.Number("mean_anomaly_deg", 0.0);
    r.Require(std::isfinite(M), "mean_anomaly_deg", "must be finite");
    o.mean_anomaly_rad = M * kDegToRad;
    k.true_anomaly_rad = TrueFromMeanAnomaly_rad(o.mean_anomaly_rad, k.eccentricity);
  } else {
    const double nu = r.Number("true_anomaly_deg", 0.0);
    r.Require(std::isfinite(nu), "true_anomaly_deg", "must be finite");
    k.true_anomaly_rad = nu * kDegToRad;
  }
  o.j2 = r.Bool("j2", true);
  // The simplified dipole's reference circle (see OrbitConfig).
  o.altitude_m = k.semi_major_axis_m - kOrbitReferenceRadius_m;
  o.inclination_rad = k.inclination_rad;
  o.raan_rad = k.raan_rad;
}

// orbit.type: tle. The set must be near-Earth (SGP4; SDP4 sets are refused) and fly inside the orbit
// shell without an SGP4 error over the whole run (checked every 60 s and at the end, so that a run
// almost never stops half-way; the propagator checks every step as well).
void ReadTleOrbit(YamlReader& r, OrbitConfig& o, const ScenarioConfig& c) {
  const bool inline_lines = r.Has("tle"), from_file = r.Has("tle_file");
  if (inline_lines == from_file) {
    r.Fail(inline_lines ? "tle_file" : "tle", "give exactly one of tle: [line1, line2] and tle_file (with tle_name)");
  }
  std::string key = "tle";
  if (inline_lines) {
    if (r.Has("tle_name")) r.Fail("tle_name", "only with tle_file");
    const std::vector<std::string> lines = r.Strings("tle", 2);
    try {
      o.tle = ParseTle(lines[0], lines[1], "line 1", "line 2");
    } catch (const InputError& e) {
      r.Fail("tle", e.what());
    }
    o.tle_where = (r.path().empty() ? "tle" : r.path() + ".tle") + " (catalog number " +
                  std::to_string(o.tle.catalog_number) + ")";
  } else {
    key = "tle_file";
    o.tle_file = r.String("tle_file", "");
    std::filesystem::path path(o.tle_file);
    if (path.is_relative()) path = std::filesystem::path(c.source_file).parent_path() / path;
    o.tle_file = path.lexically_normal().string();
    std::shared_ptr<const TleCatalog> catalog;
    try {
      catalog = ReadTleCatalog(o.tle_file);  // parsed once per process while the file is unchanged
    } catch (const InputError& e) {
      r.Fail("tle_file", e.what());  // "<file>:<line>: <rule>" after the key
    }
    o.tle_name = r.String("tle_name", "");
    if (!r.Has("tle_name") && catalog->entries.size() != 1) {
      r.Fail("tle_name", "is required: " + ClipForMessage(o.tle_file) + " holds " +
                             std::to_string(catalog->entries.size()) + " element sets");
    }
    try {
      o.tle = r.Has("tle_name") ? FindTle(*catalog, o.tle_name, "tle_name") : catalog->entries.front();
    } catch (const InputError& e) {
      r.Fail("tle_name", e.what());
    }
    o.tle_name = o.tle.name;
    o.tle_where = ClipForMessage(o.tle_file) + ":" + std::to_string(o.tle.line_number) + " (" +
                  (o.tle_name.empty() ? "its only entry" : QuoteForMessage(o.tle_name)) + ", catalog number " +
                  std::to_string(o.tle.catalog_number) + ")";
  }
  try {
    const std::unique_ptr<OrbitPropagator> orbit = MakeSgp4Propagator(o.tle, c.epoch, o.tle_where);
    for (double t_s = 0.0;; t_s = std::min(t_s + 60.0, c.duration_s)) {
      orbit->At(t_s);  // throws naming the satellite and the time
      if (t_s >= c.duration_s) break;
    }
    const Sgp4 sgp4(o.tle, o.tle_where);
    o.altitude_m = sgp4.semi_major_axis_earth_radii() * kSgp4EarthRadius_km * 1000.0 - kOrbitReferenceRadius_m;
  } catch (const InputError& e) {
    r.Fail(key, e.what());
  }
  o.inclination_rad = o.tle.inclination_deg * kDegToRad;
  o.raan_rad = o.tle.raan_deg * kDegToRad;
}

void ReadOrbit(YamlReader r, ScenarioConfig& c) {
  OrbitConfig& o = c.orbit;
  o.type = r.Choice("type", "circular", {"circular", "keplerian", "tle"});
  if (o.type == "keplerian") ReadKeplerianOrbit(r, o);
  else if (o.type == "tle") ReadTleOrbit(r, o, c);
  else ReadCircularOrbit(r, o);
  r.RejectUnknownKeys();
}

void ReadSpacecraft(YamlReader r, SpacecraftConfig& s) {
  s.inertia_kgm2 = r.Matrix3("inertia_kgm2", s.inertia_kgm2);
  for (int i = 0; i < 3; ++i) {
    r.Require(s.inertia_kgm2[4 * i] > 0.0, "inertia_kgm2", "diagonal entries must be > 0");
    for (int j = 0; j < 3; ++j) {
      const double a = s.inertia_kgm2[3 * i + j], b = s.inertia_kgm2[3 * j + i];
      r.Require(std::fabs(a - b) <= 1e-12 * std::fabs(s.inertia_kgm2[0]), "inertia_kgm2", "must be symmetric");
    }
  }
  s.inertia_scale = r.Number("inertia_scale", 1.0);
  r.Require(s.inertia_scale > 0.0 && s.inertia_scale <= 1e3, "inertia_scale", "must be within (0, 1000]");
  try {  // the plant's own check (symmetric positive definite), reported at the key
    RigidBodyPlant(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.inertia_kgm2.data()) *
                   s.inertia_scale);
  } catch (const InputError& e) {
    const std::string what = e.what();
    r.Fail("inertia_kgm2", what.substr(what.find(": ") + 2));
  }
  s.initial_attitude_rad = Radians(r.Vector3("initial_attitude_deg", {0, 0, 0}));
  s.initial_rate_rad_s = Radians(r.Vector3("initial_rate_deg_s", {0, 0, 0}));
  s.initial_wheel_momentum_Nms = r.Number("initial_wheel_momentum_Nms", 0.0);
  r.Require(std::isfinite(s.initial_wheel_momentum_Nms), "initial_wheel_momentum_Nms", "must be finite");
  r.RejectUnknownKeys();
}

void ReadSensors(YamlReader r, SensorsConfig& s) {
  constexpr double kT = 1e-9;  // nT → T, converted once here
  YamlReader m = r.Section("magnetometer");
  MagnetometerConfig& g = s.magnetometer;
  const double noise_nT = m.Number("noise_nT", 0.0);
  m.Require(std::isfinite(noise_nT) && noise_nT >= 0.0 && noise_nT <= 1e5, "noise_nT", "must be in [0, 1e5] nT");
  g.noise_T = noise_nT * kT;
  const std::array<double, 3> bias = m.Vector3("bias_nT", {0, 0, 0});
  for (double b : bias) m.Require(std::fabs(b) <= 1e6, "bias_nT", "entries must be within ±1e6 nT");
  g.bias_T = {bias[0] * kT, bias[1] * kT, bias[2] * kT};
  const std::array<double, 3> mis = m.Vector3("misalignment_deg", {0, 0, 0});
  for (double a : mis) m.Require(std::fabs(a) <= 10.0, "misalignment_deg", "entries must be within ±10° (a small rotation)");
  g.misalignment_rad = Radians(mis);
  g.scale_factor = m.Vector3("scale_factor", {0, 0, 0});
  for (double f : g.scale_factor) m.Require(std::fabs(f) < 0.5, "scale_factor", "entries must be within (−0.5, 0.5) (fractional)");
  const double resolution_nT = m.Number("resolution_nT", 0.0);
  m.Require(std::isfinite(resolution_nT) && resolution_nT >= 0.0 && resolution_nT <= 1e4, "resolution_nT",
            "must be in [0, 1e4] nT (0 = no quantization)");
  g.resolution_T = resolution_nT * kT;
  const double range_nT = m.Number("range_nT", kUnlimited);
  m.Require(range_nT > 0.0, "range_nT", "must be > 0 nT (.inf = no saturation)");
  g.range_T = range_nT * kT;
  const std::array<double, 9> coupling = m.Matrix3("rod_coupling_nT_per_Am2", {0, 0, 0, 0, 0, 0, 0, 0, 0});
  for (std::size_t i = 0; i < 9; ++i) {
    m.Require(std::isfinite(coupling[i]) && std::fabs(coupling[i]) <= 1e6, "rod_coupling_nT_per_Am2",
              "entries must be finite and within ±1e6 nT/(A·m²)");
    g.rod_coupling_T_per_Am2[i] = coupling[i] * kT;
  }
  m.RejectUnknownKeys();
  YamlReader a = r.Section("attitude");
  const double noise_deg = a.Number("noise_deg", 0.0);
  a.Require(std::isfinite(noise_deg) && noise_deg >= 0.0 && noise_deg <= 10.0, "noise_deg", "must be in [0, 10] degrees");
  s.attitude.noise_rad = noise_deg * kDegToRad;
  a.RejectUnknownKeys();
  r.RejectUnknownKeys();
}

void ReadActuators(YamlReader r, ActuatorLimits& a) {
  YamlReader rods = r.Section("rods");
  if (rods.Has("axes")) {
    a.rod_axes = {false, false, false};
    const std::vector<std::string> axes = rods.StringList("axes", {});
    rods.Require(!axes.empty(), "axes", "needs at least one of x, y, z");
    for (const std::string& axis : axes) {
      const std::size_t i = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : 3;
      rods.Require(i < 3, "axes", "each entry must be x, y or z");
      rods.Require(!a.rod_axes[i], "axes", "lists an axis twice");
      a.rod_axes[i] = true;
    }
  }
  if (rods.IsList("max_dipole_Am2")) {
    const std::array<double, 3> limits = rods.Vector3("max_dipole_Am2", {kUnlimited, kUnlimited, kUnlimited});
    for (double m : limits) rods.Require(m > 0.0, "max_dipole_Am2", "each entry must be > 0 (.inf for no limit)");
    a.max_rod_dipole_Am2 = limits;
  } else {
    const double max_dipole = rods.Number("max_dipole_Am2", kUnlimited);
    rods.Require(max_dipole > 0.0, "max_dipole_Am2", "must be > 0 (.inf for no limit)");
    a.max_rod_dipole_Am2 = {max_dipole, max_dipole, max_dipole};
  }
  a.rod_resolution_Am2 = rods.Number("resolution_Am2", 0.0);
  rods.Require(std::isfinite(a.rod_resolution_Am2) && a.rod_resolution_Am2 >= 0.0, "resolution_Am2",
               "must be finite and ≥ 0 (0 = no quantization)");
  a.rod_duty_cycle = rods.Number("duty_cycle", 1.0);
  rods.Require(a.rod_duty_cycle > 0.0 && a.rod_duty_cycle <= 1.0, "duty_cycle", "must be in (0, 1]");
  rods.RejectUnknownKeys();
  YamlReader wheel = r.Section("wheel");
  a.max_wheel_torque_Nm = wheel.Number("max_torque_Nm", kUnlimited);
  a.max_wheel_momentum_Nms = wheel.Number("max_momentum_Nms", kUnlimited);
  wheel.Require(a.max_wheel_torque_Nm > 0.0, "max_torque_Nm", "must be > 0 (.inf for no limit)");
  wheel.Require(a.max_wheel_momentum_Nms > 0.0, "max_momentum_Nms", "must be > 0 (.inf for no limit)");
  wheel.RejectUnknownKeys();
  r.RejectUnknownKeys();
}

}  // namespace

long long ScenarioConfig::StepCount() const { return Multiple(duration_s, step_s); }
long long ScenarioConfig::StepsPerControlSample() const {
  return Multiple(controller.control_period_s > 0 ? controller.control_period_s : step_s, step_s);
}
long long ScenarioConfig::StepsPerLogSample() const {
  return log_interval_s > 0 ? Multiple(log_interval_s, step_s) : 0;
}

bool ScenarioConfig::SensorColumns() const {
  bool magnetometer_loop = false;
  for (const auto& loop : loops) magnetometer_loop = magnetometer_loop || loop.field_from_magnetometer;
  const ActuatorLimits rods_default;
  return magnetometer_loop || !sensors.magnetometer.Ideal() || sensors.attitude.noise_rad > 0.0 ||
         actuators.rod_axes != rods_default.rod_axes || actuators.rod_resolution_Am2 > 0.0 ||
         actuators.rod_duty_cycle < 1.0;
}

ScenarioConfig LoadScenarioConfig(const std::string& path, const std::vector<std::string>& set_flags) {
  auto source = std::make_shared<YamlSource>();
  YAML::Node root = LoadYamlWithOverrides(path, set_flags, *source);
  YamlReader r(root, "", source);
  ScenarioConfig c;
  c.source_file = path;
  c.name = std::filesystem::path(path).stem().string();

  const std::string epoch_text = r.RequiredString("epoch");
  try {
    c.epoch = ParseUtcIso8601(epoch_text, "epoch");
  } catch (const InputError&) {
    r.Fail("epoch", "expected a UTC ISO-8601 time such as 2016-01-01T00:00:00Z");
  }
  c.duration_s = r.RequiredNumber("duration_s");
  c.step_s = r.RequiredNumber("step_s");
  r.Require(std::isfinite(c.step_s) && c.step_s > 0.0 && c.step_s <= 60.0, "step_s", "must be in (0, 60] s");
  r.Require(std::isfinite(c.duration_s) && c.duration_s > 0.0 && c.duration_s <= 1e8, "duration_s",
            "must be in (0, 1e8] s");
  r.Require(c.StepCount() > 0, "duration_s", "must be a whole multiple of step_s");

  ReadOrbit(r.Section("orbit"), c);
  ReadSpacecraft(r.Section("spacecraft"), c.spacecraft);

  {
    YamlReader ctl = r.Section("controller");
    c.controller.gains[0] = ReadGains(ctl.Section("roll"));
    c.controller.gains[1] = ReadGains(ctl.Section("pitch"));
    c.controller.gains[2] = ReadGains(ctl.Section("yaw"));
    c.controller.control_period_s = ctl.Number("control_period_s", 0.0);
    ctl.Require(c.controller.control_period_s >= 0.0 && c.StepsPerControlSample() > 0, "control_period_s",
                "must be 0 (= step_s) or a positive whole multiple of step_s");
    c.controller.derivative_on = ctl.Choice("derivative_on", "measurement", {"measurement", "error"});
    ctl.RejectUnknownKeys();
  }

  {
    auto list = r.List("commands");
    if (list.empty()) r.Fail("commands", "needs at least one entry {time_s, roll_deg, pitch_deg, yaw_deg}");
    double previous = -1.0;
    for (auto& e : list) {
      AttitudeCommand cmd;
      cmd.time_s = e.Number("time_s", 0.0);
      e.Require(cmd.time_s >= 0.0 && cmd.time_s > previous, "time_s", "must be ≥ 0 and increase from entry to entry");
      previous = cmd.time_s;
      const char* angle_keys[] = {"roll_deg", "pitch_deg", "yaw_deg"};
      for (int i = 0; i < 3; ++i) {
        cmd.angles_rad[i] = e.Number(angle_keys[i], 0.0) * kDegToRad;
        e.Require(std::fabs(cmd.angles_rad[i]) < kPi / 2, angle_keys[i], "angles must be within ±90°");
      }
      e.RejectUnknownKeys();
      c.commands.push_back(cmd);
    }
  }

  ReadActuators(r.Section("actuators"), c.actuators);
  ReadSensors(r.Section("sensors"), c.sensors);
  c.seed = r.Unsigned64("seed", 0);

  {
    YamlReader a = r.Section("allocation");
    c.allocation.method = a.Choice("method", "eq24", {"eq24", "least_squares", "cross_product"});
    if (c.allocation.method != "cross_product") {
      a.Require(c.actuators.rod_axes[0] && c.actuators.rod_axes[2], "method",
                "eq24 and least_squares need rods on x and z (actuators.rods.axes); cross_product takes any");
    }
    c.allocation.singular_fraction = a.Number("singular_fraction", kDefaultSingularFraction);
    c.allocation.regularization = a.Number("regularization", 1e-6);
    a.Require(c.allocation.singular_fraction > 0.0 && c.allocation.singular_fraction < 1.0, "singular_fraction",
              "must be in (0, 1)");
    a.Require(c.allocation.regularization > 0.0 && c.allocation.regularization < 1.0, "regularization",
              "must be in (0, 1)");
    a.RejectUnknownKeys();
  }

  {
    YamlReader d = r.Section("disturbances");
    c.disturbances.gravity_gradient = d.Bool("gravity_gradient", false);
    c.disturbances.residual_dipole_Am2 = d.Vector3("residual_dipole_Am2", {0, 0, 0});
    d.RejectUnknownKeys();
  }

  {
    YamlReader f = r.Section("field");
    c.data_dir = f.String("data_dir", "");  // first: the models below are looked up with it
    c.truth = ReadFieldSpec(f.Section("truth"), false, c.data_dir);
    c.allow_outside_validity = f.Bool("allow_outside_validity", false);
    f.RejectUnknownKeys();
  }

  {
    auto list = r.List("loops");
    if (list.empty()) r.Fail("loops", "needs at least one loop {name, actuation, model}");
    for (auto& e : list) {
      LoopConfig loop;
      loop.name = e.RequiredWord("name", "it names the CSV file");
      for (const auto& other : c.loops) e.Require(other.name != loop.name, "name", "must be unique");
      loop.ideal = e.Choice("actuation", "allocation", {"ideal", "allocation"}) == "ideal";
      if (loop.ideal) {
        if (e.Has("model")) e.Fail("model", "an ideal loop applies T_c directly and uses no field model");
        if (e.Has("field")) e.Fail("field", "an ideal loop applies T_c directly and uses no field");
      } else {
        loop.field_from_magnetometer = e.Choice("field", "model", {"model", "magnetometer"}) == "magnetometer";
        if (loop.field_from_magnetometer) {
          if (e.Has("model")) e.Fail("model", "a loop with field: magnetometer allocates with the reading, not a model");
        } else {
          if (!e.Has("model")) e.Fail("model", "an allocation loop needs its on-board field model {model, kind}");
          loop.model = ReadFieldSpec(e.Section("model"), true, c.data_dir);
        }
      }
      e.RejectUnknownKeys();
      c.loops.push_back(loop);
    }
  }

  {
    YamlReader o = r.Section("output");
    c.log_interval_s = o.Number("log_interval_s", 1.0);
    o.Require(c.log_interval_s == 0.0 || (c.log_interval_s > 0.0 && c.StepsPerLogSample() > 0), "log_interval_s",
              "must be 0 (no logs) or a positive whole multiple of step_s");
    c.log_digits = o.Integer("log_digits", 9);
    o.Require(c.log_digits >= 1 && c.log_digits <= 17, "log_digits",
              "must be 1 to 17 significant digits (17 reads back to the same double)");
    o.RejectUnknownKeys();
  }

  {
    YamlReader m = r.Section("metrics");
    c.metrics.settling_band_rad = m.Number("settling_band_deg", 0.1) * kDegToRad;
    c.metrics.convergence_tolerance_rad = m.Number("convergence_tolerance_deg", 1.0) * kDegToRad;
    m.Require(c.metrics.settling_band_rad > 0.0, "settling_band_deg", "must be > 0");
    m.Require(c.metrics.convergence_tolerance_rad > 0.0, "convergence_tolerance_deg", "must be > 0");
    m.RejectUnknownKeys();
  }
  {
    YamlReader p = r.Section("penalty");
    const bool explicit_reference = p.Has("reference");
    c.penalty_reference = p.String("reference", "igrf");
    const LoopConfig* reference = nullptr;
    for (const auto& loop : c.loops) {
      if (loop.name == c.penalty_reference) reference = &loop;
    }
    if (explicit_reference) {
      p.Require(reference != nullptr, "reference", "must name one of the loops");
      p.Require(!reference->ideal, "reference", "must be an allocation loop (the ideal loop has no field)");
    }
    p.RejectUnknownKeys();
  }
  ReadFlightModeSections(r, c);
  r.RejectUnknownKeys();
  return c;
}

}  // namespace magsim
