#include "loop_builder.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include "control/allocation/identity_allocator.hpp"
#include "control/laws/bdot_gain.hpp"
#include "control/laws/law_registry.hpp"
#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "core/time.hpp"
#include "dynamics/ideal_with_rods_actuators.hpp"
#include "fieldmodels/frames.hpp"
#include "orbits/orbit.hpp"

namespace magsim {
namespace {

Eigen::Vector3d ToVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

RodSet RodsOf(const ActuatorLimits& a) {
  RodSet rods;
  for (int i = 0; i < 3; ++i) {
    rods.present[i] = a.rod_axes[i];
    rods.max_dipole_Am2[i] = a.max_rod_dipole_Am2[i];
  }
  return rods;
}

// The law the loop flies: the mode switch over one law per mode when the run flies modes (or only
// unloading: then one mode of controller.law), else controller.law alone (by default the paper's PD,
// no switch in between).
std::unique_ptr<ControlLaw> MakeLaw(const LoopBuildContext& b, const LoopConfig& lc, const FlightModesLaw** modes) {
  const ScenarioConfig& c = b.config;
  const double period_s = c.ControlPeriod_s();
  const LawContext law_context{c.controller, period_s, ToVector(c.spacecraft.initial_attitude_rad),
                               BdotParameters{c.flight.bdot ? c.flight.bdot->variant : BdotVariant::kClassic,
                                              std::isfinite(b.bdot_gain) ? b.bdot_gain : 0.0, period_s},
                               RodsOf(c.actuators),
                               c.quaternion_pd,
                               b.inertia_kgm2,
                               c.spin_up,
                               c.momentum_bias};
  if (!c.FliesFlightModes()) return c.controller.law->make(law_context);
  std::vector<ModeSpec> specs = c.flight.modes;
  if (specs.empty()) {  // only `unloading`: one mode flying controller.law (pd by default)
    ModeSpec pointing;
    pointing.name = std::string(c.controller.law->name);
    pointing.law = c.controller.law;
    specs.push_back(pointing);
  }
  std::vector<std::unique_ptr<ControlLaw>> laws;
  for (const ModeSpec& m : specs) laws.push_back(m.law->make(law_context));
  // Unloading acts on a wheel: an ideal loop has none.
  std::optional<WheelUnloading> unloading;
  if (c.flight.unloading && !lc.ideal()) unloading.emplace(*c.flight.unloading, b.inertia_kgm2, b.mean_motion_rad_s);
  // The wheel_at_bias exit's target is the spin-up's bias (the loader requires the mode to be spin_up).
  const double bias_Nms = c.FliesLaw("spin_up") ? c.spin_up.bias_momentum_Nms : std::nan("");
  auto law = std::make_unique<FlightModesLaw>(ModeSequencer(std::move(specs), period_s, bias_Nms), std::move(laws),
                                              unloading);
  *modes = law.get();
  return law;
}

}  // namespace

RigidBodyState InitialBodyState(const ScenarioConfig& c, OrbitPropagator& orbit) {
  const OrbitState s0 = orbit.At(0.0);
  const Eigen::Matrix3d R_OI0 = R_OI(s0.r_I_m, s0.v_I_m_s);
  const auto& a = c.spacecraft.initial_attitude_rad;
  const Eigen::Matrix3d R_BO0 = R_BO_Nonlinear({a[0], a[1], a[2]});
  const Eigen::Matrix3d R_IB0 = (R_BO0 * R_OI0).transpose();
  RigidBodyState body;
  body.q_IB = Eigen::Quaterniond(R_IB0).normalized();
  body.w_BI_B_rad_s = ToVector(c.spacecraft.initial_rate_rad_s) + R_BO0 * orbit.AngularVelocity_OI_O(s0);
  body.wheel_momentum_Nms = c.spacecraft.initial_wheel_momentum_Nms;
  return body;
}

double EpochMeanMotion_rad_s(OrbitPropagator& orbit) {
  const OrbitState s0 = orbit.At(0.0);
  const double a_m = 1.0 / (2.0 / s0.r_I_m.norm() - s0.v_I_m_s.squaredNorm() / kEarthMu_m3_s2);
  return std::sqrt(kEarthMu_m3_s2 / (a_m * a_m * a_m));
}

double ResolveBdotGain(const ScenarioConfig& c, OrbitPropagator& orbit, const Eigen::Matrix3d& inertia,
                       const FieldSource& truth) {
  const FlightModesConfig& f = c.flight;
  if (!f.HasBdot() || !f.bdot || f.bdot->variant == BdotVariant::kBangBang) return std::nan("");
  if (!f.bdot->gain_avanzini_giulietti) return f.bdot->gain;
  const double n_rad_s = EpochMeanMotion_rad_s(orbit);
  const OrbitState s0 = orbit.At(0.0);
  const Eigen::Vector3d g1 = truth.DegreeOneAtEpoch_nT();
  const Eigen::Vector3d axis_I = R_IE(GreenwichMeanSiderealAngle(c.epoch)) * DipoleAxis_E(g1[0], g1[1], g1[2]);
  const double xi_m = OrbitToMagneticEquatorAngle_rad(s0.r_I_m.cross(s0.v_I_m_s), axis_I);
  return AvanziniGiuliettiGain_Nms(n_rad_s, SmallestPrincipalInertia_kgm2(inertia), xi_m);
}

std::vector<DisturbanceStage> MakeDisturbances(const ScenarioConfig& c, LoopEnvironment& environment,
                                               const Eigen::Matrix3d& inertia_kgm2) {
  double inclination_rad = 0.0;  // read by harris_priester_exponent: by_inclination only
  if (c.disturbances.aerodynamic && c.environment.atmosphere == AtmosphereModel::kHarrisPriester) {
    const OrbitState s = environment.orbit().At(0.0);
    const Eigen::Vector3d h = s.r_I_m.cross(s.v_I_m_s);  // the orbit normal: cos i = ĥ·ẑ
    inclination_rad = std::acos(std::clamp(h.z() / h.norm(), -1.0, 1.0));
  }
  const std::vector<Facet> facets = c.spacecraft.surface.Facets();
  const DisturbanceSetup setup{c.disturbances, inertia_kgm2, facets, c.environment.Atmosphere(inclination_rad)};
  std::vector<DisturbanceStage> stages;
  for (std::size_t i = 0; i < kDisturbances.size(); ++i) {
    auto stage = kDisturbances[i].make(setup);
    if (!stage) continue;
    if (kDisturbances[i].reads_sun(setup)) environment.EnableSun();
    stages.push_back({std::move(stage), i});
  }
  return stages;
}

Loop MakeLoop(const LoopBuildContext& b, std::size_t index) {
  const ScenarioConfig& c = b.config;
  const LoopConfig& lc = c.loops[index];
  const long long control_ratio = c.StepsPerControlSample();
  Loop L;
  L.metrics = MetricsRecorder(c.metrics.settling_band_rad, c.metrics.convergence_tolerance_rad);
  if (!c.flight.modes.empty()) {
    std::vector<std::string> mode_names;
    for (const ModeSpec& m : c.flight.modes) mode_names.push_back(m.name);
    L.metrics.TrackModes(mode_names);
  }
  L.metrics.metrics.name = lc.name;
  L.sensors = std::make_unique<SensorSuite>(c.sensors, c.seed, c.ControlPeriod_s());
  if (c.sensors.sun_sensor) b.environment.EnableSun();
  // The references of on-board determination: the loop's own field model (the truth's field for a
  // loop without one) and the ephemeris Sun (environment/sun.hpp).
  const Eigen::Vector3d* B_reference_I =
      lc.ideal() || lc.field_from_magnetometer()
          ? &b.environment.B_true_I_T()
          : b.environment.ModelField_I(lc.model, "loops[" + std::to_string(index) + "].model.model");
  const EstimatorContext estimator_context{c.sensors,
                                           c.seed,
                                           c.ControlPeriod_s(),
                                           B_reference_I,
                                           B_reference_I == &b.environment.B_true_I_T(),
                                           c.sensors.sun_sensor ? &b.environment.sun_direction_I() : nullptr,
                                           b.initial_body.q_IB};
  for (const EstimatorEntry& e : kEstimators) {
    if (!L.estimator) L.estimator = e.make(estimator_context);
  }
  if (c.sensors.attitude.DeterminesFromVectors()) L.estimation.emplace();
  L.law = MakeLaw(b, lc, &L.modes);
  L.body = b.initial_body;
  L.measurement.B_used_B_T = Eigen::Vector3d::Constant(std::nan(""));
  if (lc.ideal()) {
    L.allocator = std::make_unique<IdentityAllocator>();
    // A dipole commanded directly (B-dot) acts only through the field: the ideal loop flies it
    // through its rods (dynamics/ideal_with_rods_actuators.hpp).
    if (c.flight.HasBdot()) {
      L.actuators = std::make_unique<IdealWithRodsActuators>(c.actuators, control_ratio, c.step_s);
      L.rods_off_when_sampling = c.actuators.rod_duty_cycle < 1.0;
    } else {
      L.actuators = std::make_unique<IdealActuators>();
    }
    L.metrics.metrics.model_label = "ideal (T_c applied directly)";
    L.metrics.metrics.field_source = "";
    return L;
  }
  L.metrics.metrics.has_wheel = c.actuators.wheel;
  auto rods = std::make_unique<RodWheelActuators>(c.actuators, control_ratio, c.step_s);
  L.rods_off_when_sampling = rods->OffWhenSampling();
  L.actuators = std::move(rods);
  L.allocator = c.allocation.method->make(c.allocation, c.actuators.rod_axes);
  if (c.allocation.limit_rods) {
    L.allocator = std::make_unique<RodLimitingAllocator>(std::move(L.allocator), RodsOf(c.actuators),
                                                         c.allocation.method->uses_wheel);
  }
  if (lc.field_from_magnetometer()) {
    L.field = OnboardField::kMagnetometer;
    L.metrics.metrics.field_source = "magnetometer";
    L.metrics.metrics.model_label = "magnetometer";
    return L;
  }
  L.field = OnboardField::kModel;
  L.B_model_I = B_reference_I;  // the model the estimator references (looked up above)
  const FieldSource& source = b.environment.SourceOf(L.B_model_I);
  L.metrics.metrics.model_label = source.Label();
  L.metrics.metrics.model_file = source.file();
  return L;
}

}  // namespace magsim
