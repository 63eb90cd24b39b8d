#include "closed_loop.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "control/allocation.hpp"
#include "control/pd_controller.hpp"
#include "dynamics/actuators.hpp"
#include "dynamics/attitude.hpp"
#include "dynamics/gravity_gradient.hpp"
#include "dynamics/orbit.hpp"
#include "dynamics/rigid_body.hpp"
#include "fieldmodels/constants.hpp"
#include "fieldmodels/frames.hpp"
#include "sim/field_source.hpp"
#include "sim/orbit_source.hpp"

namespace magsim {
namespace {

// Wraps a difference of two angles in (−π, π] back into (−π, π] (cheaper than std::remainder,
// which showed up at 9 % of a run's profile).
double WrapPi(double a) {
  if (a > kPi) return a - 2.0 * kPi;
  if (a <= -kPi) return a + 2.0 * kPi;
  return a;
}

Eigen::Vector3d ToVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// Per-loop state and bookkeeping.
struct Loop {
  /// The field of the loop's on-board model this step, in I [T]: the truth's own sample when the
  /// model is the truth, else its entry of the shared model fields. Null for the ideal loop.
  const Eigen::Vector3d* B_model_I{nullptr};
  RigidBodyState body;
  PdState pd;
  // Held (zero-order hold) outputs of the last control sample.
  Eigen::Vector3d T_c_B{Eigen::Vector3d::Zero()};
  Eigen::Vector3d m_cmd_B{Eigen::Vector3d::Zero()};
  double tau_w_cmd{0.0};
  bool near_singular{false};
  Eigen::Vector3d B_model_B{Eigen::Vector3d::Constant(std::nan(""))};
  LoopMetrics metrics;
  bool alive{true};
  double last_unsettled_time_s{0.0};
  bool ever_unsettled{false};
};

// A loop whose numbers stop being finite stops there, before the non-finite values reach its log or
// its metrics: what it wrote and summed so far stays finite, and its status says why it stopped.
void StopNonFinite(Loop& L, double t_s, const std::string& what) {
  L.alive = false;
  L.metrics.status = "non_finite";
  L.metrics.message = what + " became non-finite at t = " + std::to_string(t_s) +
                      " s; the loop stopped there and its metrics cover the run up to that step";
}

struct CommandSchedule {
  const std::vector<AttitudeCommand>& commands;
  // Active command at step time t (the last entry whose time ≤ t; before the first, the first).
  Eigen::Vector3d At(double t, std::size_t& cursor) const {
    while (cursor + 1 < commands.size() && commands[cursor + 1].time_s <= t) ++cursor;
    return ToVector(commands[cursor].angles_rad);
  }
};

const ActuatorLimits& CheckedLimits(const ActuatorLimits& limits) {
  CheckActuatorLimits(limits);
  return limits;
}

// Everything a run builds before its first step; each constructor validates its part (InputError).
// Built in place and never moved: the loops point into `model_field_I` and at `B_true_I`.
struct ClosedLoopSetup {
  explicit ClosedLoopSetup(const ScenarioConfig& c);
  ClosedLoopSetup(const ClosedLoopSetup&) = delete;
  ClosedLoopSetup& operator=(const ClosedLoopSetup&) = delete;

  std::unique_ptr<OrbitPropagator> orbit;  // chosen once from orbit.type
  Eigen::Matrix3d inertia;
  RigidBodyPlant plant;
  DiscretePdController controller;
  const ActuatorLimits& limits;
  // The truth and every distinct on-board model, each built once; a loop whose model is the truth
  // reuses the truth sample of the step. The loops point at these per-step fields (reserved: at
  // most one model per loop, so the pointers stay valid).
  FieldSource truth;
  Eigen::Vector3d B_true_I{Eigen::Vector3d::Zero()};
  std::vector<std::unique_ptr<FieldSource>> models;
  std::vector<Eigen::Vector3d> model_field_I;
  std::vector<Loop> loops;
};

ClosedLoopSetup::ClosedLoopSetup(const ScenarioConfig& c)
    : orbit(MakeOrbitPropagator(c)),
      inertia(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.spacecraft.inertia_kgm2.data()) *
              c.spacecraft.inertia_scale),
      plant(inertia),
      controller(c.controller.gains, c.step_s * c.StepsPerControlSample()),
      limits(CheckedLimits(c.actuators)),
      truth(c.truth, c),
      loops(c.loops.size()) {
  model_field_I.reserve(c.loops.size());
  for (std::size_t i = 0; i < c.loops.size(); ++i) {
    Loop& L = loops[i];
    L.metrics.name = c.loops[i].name;
    if (c.loops[i].ideal) {
      L.metrics.model_label = "ideal (T_c applied directly)";
      continue;
    }
    const FieldSpec& spec = c.loops[i].model;
    const FieldSource* source = &truth;
    L.B_model_I = &B_true_I;
    if (spec != c.truth) {
      std::size_t j = 0;
      while (j < models.size() && !(models[j]->spec() == spec)) ++j;
      if (j == models.size()) {
        models.push_back(std::make_unique<FieldSource>(spec, c));
        model_field_I.emplace_back(Eigen::Vector3d::Zero());
      }
      source = models[j].get();
      L.B_model_I = &model_field_I[j];
    }
    L.metrics.model_label = source->Label();
    L.metrics.model_file = source->file();
  }
}

}  // namespace

double PenaltyPercent(double e_model, double e_reference) {
  return e_reference != 0.0 ? 100.0 * (e_model - e_reference) / e_reference : std::nan("");
}

ScenarioCheck CheckScenario(const ScenarioConfig& c) {
  const ClosedLoopSetup setup(c);
  ScenarioCheck check{setup.truth.Label(), setup.truth.file(), {}};
  for (const Loop& L : setup.loops) check.loop_models.push_back(L.metrics.model_label);
  return check;
}

RunSummary RunClosedLoop(const ScenarioConfig& c, const SampleSink& sink, const ProgressSink& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = c.step_s;
  const long long steps = c.StepCount();
  const long long control_ratio = c.StepsPerControlSample();
  const long long log_ratio = sink ? c.StepsPerLogSample() : 0;

  ClosedLoopSetup setup(c);
  OrbitPropagator& orbit = *setup.orbit;
  const Eigen::Matrix3d& inertia = setup.inertia;
  const RigidBodyPlant& plant = setup.plant;
  const DiscretePdController& controller = setup.controller;
  const ActuatorLimits& limits = setup.limits;
  const bool derivative_on_measurement = c.controller.derivative_on == "measurement";
  const bool allocate_eq24 = c.allocation.method == "eq24";  // decided once, not per sample
  const Eigen::Vector3d residual_dipole_B = ToVector(c.disturbances.residual_dipole_Am2);
  const bool has_residual = residual_dipole_B.squaredNorm() > 0.0;
  const FieldSource& truth = setup.truth;
  Eigen::Vector3d& B_true_I = setup.B_true_I;
  const std::vector<std::unique_ptr<FieldSource>>& models = setup.models;
  std::vector<Eigen::Vector3d>& model_field_I = setup.model_field_I;
  std::vector<Loop>& loops = setup.loops;

  // Initial state: attitude relative to O and rate relative to O (docs/CONVENTIONS.md).
  {
    const OrbitState s0 = orbit.At(0.0);
    const Eigen::Matrix3d R_OI0 = R_OI(s0.r_I_m, s0.v_I_m_s);
    const auto& a = c.spacecraft.initial_attitude_rad;
    const Eigen::Matrix3d R_BO0 = R_BO_Nonlinear({a[0], a[1], a[2]});
    const Eigen::Matrix3d R_IB0 = (R_BO0 * R_OI0).transpose();
    const Eigen::Vector3d w_BI_B0 =
        ToVector(c.spacecraft.initial_rate_rad_s) + R_BO0 * orbit.AngularVelocity_OI_O(s0);
    for (Loop& L : loops) {
      // Derivative on the measurement: the filter starts at its steady value −attitude, so t = 0 gives
      // no kick. On the error it starts at 0, as a transfer-function block does.
      if (derivative_on_measurement) L.pd.filter_rad = -Eigen::Vector3d(a[0], a[1], a[2]);
      L.body.q_IB = Eigen::Quaterniond(R_IB0).normalized();
      L.body.w_BI_B_rad_s = w_BI_B0;
      L.body.wheel_momentum_Nms = c.spacecraft.initial_wheel_momentum_Nms;
    }
  }

  const CommandSchedule schedule{c.commands};
  std::size_t command_cursor = 0;
  OrbitSample sample;
  const double settle_band = c.metrics.settling_band_rad;

  for (long long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;  // integer tick → time, no accumulated sum
    const bool last = k == steps;
    const OrbitState s = orbit.At(t);
    sample.r_I_m = s.r_I_m;
    sample.R_OI = R_OI(s.r_I_m, s.v_I_m_s);
    sample.R_IE = R_IE(GreenwichMeanSiderealAngle(c.epoch.PlusSeconds(t)));
    sample.r_E_m = sample.R_IE.transpose() * s.r_I_m;
    sample.arg_latitude_rad = s.arg_latitude_rad;
    B_true_I = truth.Field_I_T(sample);
    const bool control_sample = k % control_ratio == 0;
    if (control_sample) {
      for (std::size_t j = 0; j < models.size(); ++j) model_field_I[j] = models[j]->Field_I_T(sample);
    }
    const Eigen::Vector3d command = schedule.At(t, command_cursor);
    if (progress && k % kProgressIntervalSteps == 0) progress(k);

    for (std::size_t li = 0; li < loops.size(); ++li) {
      Loop& L = loops[li];
      if (!L.alive) continue;
      const Eigen::Matrix3d R_BI = L.body.q_IB.conjugate().toRotationMatrix();
      const Eigen::Matrix3d R_BO = R_BI * sample.R_OI.transpose();
      const EulerAngles321 angles = Euler321From_R_BO(R_BO);
      const Eigen::Vector3d attitude(angles.roll_rad, angles.pitch_rad, angles.yaw_rad);
      const Eigen::Vector3d error(WrapPi(command.x() - attitude.x()), WrapPi(command.y() - attitude.y()),
                                  WrapPi(command.z() - attitude.z()));
      const double error_max = error.cwiseAbs().maxCoeff();
      if (error_max > settle_band) {
        L.last_unsettled_time_s = t;
        L.ever_unsettled = true;
      }
      const Eigen::Vector3d B_true_B = R_BI * B_true_I;

      if (last) {
        L.metrics.final_attitude_rad = {attitude.x(), attitude.y(), attitude.z()};
        L.metrics.final_error_rad = {error.x(), error.y(), error.z()};
        if (log_ratio > 0 && k % log_ratio == 0) {
          sink(li, {t, L.metrics.final_attitude_rad, L.body.w_BI_B_rad_s, L.T_c_B, Eigen::Vector3d::Zero(),
                    Eigen::Vector3d::Zero(), 0.0, L.body.wheel_momentum_Nms, L.B_model_B, B_true_B});
        }
        continue;
      }

      if (control_sample) {
        // With the derivative on the measurement the filter runs on −attitude; shifting its state
        // by the command makes DiscretePdController's (e − x) equal (−attitude − x_measured).
        PdState shifted = L.pd;
        if (derivative_on_measurement) shifted.filter_rad += command;
        L.T_c_B = controller.Output(error, shifted);
        PdState next = controller.Update(error, shifted);
        if (derivative_on_measurement) next.filter_rad -= command;
        L.pd = next;
        if (L.B_model_I) {
          L.B_model_B = R_BI * *L.B_model_I;
          const AllocationResult a =
              allocate_eq24
                  ? AllocateEq24(L.T_c_B, L.B_model_B, c.allocation.singular_fraction)
                  : AllocateLeastSquares(L.T_c_B, L.B_model_B, c.allocation.regularization);
          L.m_cmd_B = a.m_B_Am2;
          L.tau_w_cmd = a.tau_wheel_Nm;
          L.near_singular = a.near_singular;
        }
      }

      Eigen::Vector3d T_ext_B, tau_B, m_B = Eigen::Vector3d::Zero();
      double tau_w = 0.0;
      if (!L.B_model_I) {  // the ideal loop
        T_ext_B = L.T_c_B;
        tau_B = L.T_c_B;
      } else {
        const ActuatorOutput out =
            ApplyActuators(L.m_cmd_B, L.tau_w_cmd, L.body.wheel_momentum_Nms, B_true_B, limits);
        T_ext_B = out.T_mag_B_Nm;
        tau_B = out.tau_B_Nm;
        m_B = out.m_B_Am2;
        tau_w = out.tau_wheel_Nm;
        L.metrics.rod_saturated_steps += out.rod_saturated;
        L.metrics.wheel_saturated_steps += out.wheel_saturated;
        L.metrics.near_singular_steps += L.near_singular;
      }
      if (!L.T_c_B.allFinite() || !tau_B.allFinite() || !m_B.allFinite() || !std::isfinite(tau_w)) {
        StopNonFinite(L, t, "the commanded torque or the actuator outputs");
        continue;
      }
      if (log_ratio > 0 && k % log_ratio == 0) {
        sink(li, {t, {attitude.x(), attitude.y(), attitude.z()}, L.body.w_BI_B_rad_s, L.T_c_B, tau_B, m_B, tau_w,
                  L.body.wheel_momentum_Nms, L.B_model_B, B_true_B});
      }
      if (c.disturbances.gravity_gradient) T_ext_B += GravityGradientTorque_B_Nm(inertia, R_BI * sample.r_I_m);
      if (has_residual) T_ext_B += residual_dipole_B.cross(B_true_B);

      LoopMetrics& M = L.metrics;
      // Sums formed first and committed only when finite (a huge finite dipole can overflow m·m).
      const Eigen::Vector3d effort_commanded = M.effort_commanded_Nms + L.T_c_B.cwiseAbs() * dt;
      const Eigen::Vector3d effort_applied = M.effort_applied_Nms + tau_B.cwiseAbs() * dt;
      const double dipole_effort = M.dipole_effort_Am2s + (std::fabs(m_B.x()) + std::fabs(m_B.z())) * dt;
      const double dipole_energy = M.dipole_energy_A2m4s + m_B.squaredNorm() * dt;
      const double wheel_effort = M.wheel_effort_Nms + std::fabs(tau_w) * dt;
      if (!effort_commanded.allFinite() || !effort_applied.allFinite() || !std::isfinite(dipole_effort) ||
          !std::isfinite(dipole_energy) || !std::isfinite(wheel_effort)) {
        StopNonFinite(L, t, "an effort integral");
        continue;
      }
      M.effort_commanded_Nms = effort_commanded;
      M.effort_applied_Nms = effort_applied;
      M.dipole_effort_Am2s = dipole_effort;
      M.dipole_energy_A2m4s = dipole_energy;
      M.wheel_effort_Nms = wheel_effort;
      M.max_dipole_Am2 = std::max({M.max_dipole_Am2, std::fabs(m_B.x()), std::fabs(m_B.z())});

      const RigidBodyState next = plant.Step(L.body, T_ext_B, tau_w, dt);
      if (!next.w_BI_B_rad_s.allFinite() || !next.q_IB.coeffs().allFinite() || !std::isfinite(next.wheel_momentum_Nms)) {
        StopNonFinite(L, t + dt, "the state");  // L.body keeps the last finite state
        continue;
      }
      L.body = next;
    }
  }

  RunSummary summary;
  summary.truth_label = truth.Label();
  summary.truth_model_file = truth.file();
  summary.steps = steps;
  for (Loop& L : loops) {
    LoopMetrics& M = L.metrics;
    M.final_wheel_momentum_Nms = L.body.wheel_momentum_Nms;
    M.settling_time_s = !L.ever_unsettled ? 0.0
                        : L.last_unsettled_time_s >= static_cast<double>(steps) * dt ? std::nan("")
                                                                                     : L.last_unsettled_time_s + dt;
    double worst = 0.0;
    for (double e : M.final_error_rad) worst = std::max(worst, std::fabs(e));
    M.converged = L.alive && worst <= c.metrics.convergence_tolerance_rad;
    if (!L.alive) {
      M.settling_time_s = std::nan("");
    }
    summary.loops.push_back(M);
  }
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace magsim
