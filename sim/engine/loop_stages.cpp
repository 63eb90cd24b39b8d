#include "loop_stages.hpp"

#include <cmath>

#include "control/pd_attitude_law.hpp"
#include "core/attitude.hpp"

namespace magsim {
namespace {

Eigen::Vector3d ToVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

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

std::unique_ptr<PdAttitudeLaw> MakePdAttitudeLaw(const ScenarioConfig& c) {
  return std::make_unique<PdAttitudeLaw>(c.controller.gains, c.step_s * static_cast<double>(c.StepsPerControlSample()),
                                         c.controller.derivative_on == "measurement",
                                         ToVector(c.spacecraft.initial_attitude_rad));
}

Loop MakeLoopFromConfig(const ScenarioConfig& c, std::size_t index, LoopEnvironment& environment,
                        const RigidBodyState& initial_body) {
  const LoopConfig& lc = c.loops[index];
  const long long control_ratio = c.StepsPerControlSample();
  Loop L;
  L.metrics = MetricsRecorder(c.metrics.settling_band_rad, c.metrics.convergence_tolerance_rad);
  L.metrics.metrics.name = lc.name;
  L.sensors = std::make_unique<LoopSensors>(c.sensors, lc.field_from_magnetometer, c.seed);
  L.law = MakePdAttitudeLaw(c);
  L.body = initial_body;
  L.measurement.B_used_B_T = Eigen::Vector3d::Constant(std::nan(""));
  if (lc.ideal) {
    L.actuators = std::make_unique<IdealActuators>();
    L.metrics.metrics.model_label = "ideal (T_c applied directly)";
    L.metrics.metrics.field_source = "";
    return L;
  }
  auto rods = std::make_unique<RodWheelActuators>(c.actuators, control_ratio);
  L.rods_off_when_sampling = rods->OffWhenSampling();
  L.actuators = std::move(rods);
  L.allocator = MakeAllocatorFromConfig(c.allocation, c.actuators.rod_axes);
  if (lc.field_from_magnetometer) {
    L.metrics.metrics.field_source = "magnetometer";
    L.metrics.metrics.model_label = "magnetometer";
    return L;
  }
  L.B_model_I = environment.ModelField_I(lc.model);
  const FieldSource& source = environment.SourceOf(L.B_model_I);
  L.metrics.metrics.model_label = source.Label();
  L.metrics.metrics.model_file = source.file();
  return L;
}

}  // namespace magsim
