#include "closed_loop.hpp"

#include <chrono>
#include <cmath>

#include <Eigen/Geometry>

#include "core/attitude.hpp"
#include "dynamics/gravity_gradient.hpp"
#include "dynamics/rigid_body_batch.hpp"
#include "sim/engine/loop_environment.hpp"
#include "sim/engine/loop_flight_modes.hpp"
#include "sim/engine/loop_stages.hpp"

namespace magsim {
namespace {

Eigen::Vector3d ToVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

struct CommandSchedule {
  const std::vector<AttitudeCommand>& commands;
  // Active command at step time t (the last entry whose time ≤ t; before the first, the first).
  Eigen::Vector3d At(double t, std::size_t& cursor) const {
    while (cursor + 1 < commands.size() && commands[cursor + 1].time_s <= t) ++cursor;
    return ToVector(commands[cursor].angles_rad);
  }
};

// The plant side of the disturbances: gravity gradient and a body-fixed residual dipole, from the
// TRUE attitude and field.
struct Disturbances {
  const Eigen::Matrix3d& inertia;
  bool gravity_gradient;
  Eigen::Vector3d residual_dipole_B;
  bool has_residual;
  Eigen::Vector3d Torque_B_Nm(const Eigen::Matrix3d& R_BI, const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& B_true_B,
                              Eigen::Vector3d T_ext_B) const {
    if (gravity_gradient) T_ext_B += GravityGradientTorque_B_Nm(inertia, R_BI * r_I_m);
    if (has_residual) T_ext_B += residual_dipole_B.cross(B_true_B);
    return T_ext_B;
  }
};

// A loop whose numbers stop being finite stops there, before the non-finite values reach its log or
// its metrics: what it wrote and summed so far stays finite, and its status says why it stopped.
void StopNonFinite(Loop& L, double t_s, const std::string& what) {
  L.alive = false;
  L.metrics.metrics.status = "non_finite";
  L.metrics.metrics.message = what + " became non-finite at t = " + std::to_string(t_s) +
                              " s; the loop stopped there and its metrics cover the run up to that step";
}

constexpr const char* kNonFiniteOutputs = "the commanded torque or the actuator outputs";

bool FiniteCommandAndOutputs(const LawOutput& law, const ActuatorOutput& out) {
  return law.T_c_B_Nm.allFinite() && out.tau_B_Nm.allFinite() && out.m_B_Am2.allFinite() &&
         std::isfinite(out.tau_wheel_Nm);
}

// Everything a run builds before its first step; each part validates itself (InputError).
struct ClosedLoopSetup {
  explicit ClosedLoopSetup(const ScenarioConfig& c)
      : inertia(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.spacecraft.inertia_kgm2.data()) *
                c.spacecraft.inertia_scale),
        plant(inertia),
        environment(c) {
    loops.reserve(c.loops.size());
    const RigidBodyState initial_body = InitialBodyState(c, environment.orbit());
    const bool flight_modes = FliesFlightModes(c);
    double mean_motion_rad_s = 0.0;
    if (flight_modes) {
      bdot_gain = ResolveBdotGain(c, environment.orbit(), inertia, environment.truth());
      mean_motion_rad_s = EpochMeanMotion_rad_s(environment.orbit());
    }
    for (std::size_t i = 0; i < c.loops.size(); ++i) {
      loops.push_back(MakeLoopFromConfig(c, i, environment, initial_body));
      if (flight_modes) AddFlightModes(c, i, bdot_gain, inertia, mean_motion_rad_s, loops.back());
    }
  }
  Eigen::Matrix3d inertia;
  RigidBodyPlant plant;
  LoopEnvironment environment;
  std::vector<Loop> loops;
  double bdot_gain{std::nan("")};  ///< resolved B-dot gain (k* for avanzini_giulietti); NaN without bdot
};

}  // namespace

double PenaltyPercent(double e_model, double e_reference) {
  return e_reference != 0.0 ? 100.0 * (e_model - e_reference) / e_reference : std::nan("");
}

ScenarioCheck CheckScenario(const ScenarioConfig& c) {
  const ClosedLoopSetup setup(c);
  ScenarioCheck check{setup.environment.truth().Label(), setup.environment.truth().file(), {}, setup.bdot_gain};
  for (const Loop& L : setup.loops) check.loop_models.push_back(L.metrics.metrics.model_label);
  return check;
}

RunSummary RunClosedLoop(const ScenarioConfig& c, const SampleSink& sink, const ProgressSink& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = c.step_s;
  const long long steps = c.StepCount();
  const long long control_ratio = c.StepsPerControlSample();
  const long long log_ratio = sink ? c.StepsPerLogSample() : 0;

  ClosedLoopSetup setup(c);
  LoopEnvironment& env = setup.environment;
  const RigidBodyPlant& plant = setup.plant;
  std::vector<Loop>& loops = setup.loops;
  const Eigen::Vector3d residual_dipole_B = ToVector(c.disturbances.residual_dipole_Am2);
  const Disturbances disturbances{setup.inertia, c.disturbances.gravity_gradient, residual_dipole_B,
                                  residual_dipole_B.squaredNorm() > 0.0};
  const CommandSchedule schedule{c.commands};
  std::size_t command_cursor = 0;
  const Eigen::Vector3d no_rod_field = Eigen::Vector3d::Zero();
  RigidBodyBatch bodies(plant);
  std::vector<std::size_t> stepping;  // the loops whose bodies are in `bodies` this step
  stepping.reserve(loops.size());

  for (long long k = 0; k <= steps; ++k) {
    const bool last = k == steps;
    const long long step_in_period = k % control_ratio;
    const bool control_sample = step_in_period == 0;
    env.Update(k, control_sample);  // environment: orbit, Earth rotation, truth and model fields
    const double t = env.time_s();
    const OrbitSample& sample = env.sample();
    const Eigen::Vector3d command = schedule.At(t, command_cursor);
    if (progress && k % kProgressIntervalSteps == 0) progress(k);
    const bool log_now = log_ratio > 0 && k % log_ratio == 0;

    std::size_t alive = 0;
    for (const Loop& L : loops) alive += L.alive;
    bodies.Resize(alive);  // a no-op unless a loop stopped
    stepping.clear();
    for (std::size_t li = 0; li < loops.size(); ++li) {
      Loop& L = loops[li];
      if (!L.alive) continue;
      // The truth of this loop: attitude relative to O and the true field in body axes.
      const Eigen::Matrix3d R_BI = L.body.q_IB.conjugate().toRotationMatrix();
      const Eigen::Matrix3d R_BO = R_BI * sample.R_OI.transpose();
      const EulerAngles321 angles = Euler321From_R_BO(R_BO);
      const Eigen::Vector3d attitude(angles.roll_rad, angles.pitch_rad, angles.yaw_rad);
      const Eigen::Vector3d B_true_B = R_BI * env.B_true_I_T();
      const Eigen::Vector3d error = L.metrics.ObserveAttitude(t, command, attitude);

      if (last) {
        const std::size_t mode = L.modes ? L.modes->sequencer().active() : 0;
        L.metrics.RecordFinal(attitude, error);
        if (log_now) {
          sink(li, {t, {attitude.x(), attitude.y(), attitude.z()}, L.body.w_BI_B_rad_s, L.law_output.T_c_B_Nm,
                    Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0, L.body.wheel_momentum_Nms,
                    L.measurement.B_used_B_T, B_true_B, L.measurement.b_meas_B_T, L.measurement.attitude_est_rad,
                    0.0, 0.0, mode});
        }
        continue;
      }

      if (control_sample) {  // sensing → control law → allocation, held until the next sample
        const Eigen::Vector3d& m_on = L.rods_off_when_sampling ? no_rod_field : L.m_delivered_B_Am2;
        L.sensors->Sample({attitude, R_BI, sample.R_OI, L.body.w_BI_B_rad_s, B_true_B, L.B_model_I, m_on}, L.measurement);
        if (L.modes) {  // the exit conditions' orbital rate and the unloading's wheel momentum
          L.measurement.w_BO_B_rad_s = L.body.w_BI_B_rad_s - R_BO * env.w_OI_O_rad_s();
          L.measurement.wheel_momentum_Nms = L.body.wheel_momentum_Nms;
        }
        L.law_output = L.law->Sample(L.measurement, command, t);
        if (L.allocator) {
          L.allocation = AllocateLawOutput(*L.allocator, L.law_output, L.measurement.B_used_B_T);
        } else {  // ideal: T_c is applied as it is; a direct dipole (B-dot) goes to the rods as it is
          L.allocation.m_B_Am2 = L.law_output.m_direct_B_Am2;
        }
      }

      // Actuators against the true field, then disturbances, metrics and one plant step.
      const ActuatorOutput out =
          L.actuators->Apply({L.law_output.T_c_B_Nm, L.allocation.m_B_Am2, L.allocation.tau_wheel_Nm},
                             L.body.wheel_momentum_Nms, B_true_B, step_in_period);
      // Non-finite commands or outputs stop the loop before they reach its log; between log rows the
      // effort sums below, which add |T_c|, |τ|, |m| and |τ_w|, catch them at no extra cost.
      if (log_now && !FiniteCommandAndOutputs(L.law_output, out)) {
        StopNonFinite(L, t, kNonFiniteOutputs);
        continue;
      }
      L.m_delivered_B_Am2 = out.m_B_Am2;
      if (log_now) {
        sink(li, {t, {attitude.x(), attitude.y(), attitude.z()}, L.body.w_BI_B_rad_s, L.law_output.T_c_B_Nm,
                  out.tau_B_Nm, out.m_B_Am2, out.tau_wheel_Nm, L.body.wheel_momentum_Nms, L.measurement.B_used_B_T,
                  B_true_B, L.measurement.b_meas_B_T, L.measurement.attitude_est_rad, out.rod_on_fraction,
                  out.m_B_Am2.y(), L.modes ? L.modes->sequencer().active() : 0});  // the mode of this sample
      }
      const Eigen::Vector3d T_ext_B = disturbances.Torque_B_Nm(R_BI, sample.r_I_m, B_true_B, out.T_mag_B_Nm);
      if (!L.metrics.Accumulate(L.law_output.T_c_B_Nm, out, L.allocation.near_singular, dt)) {
        StopNonFinite(L, t, FiniteCommandAndOutputs(L.law_output, out) ? "an effort integral" : kNonFiniteOutputs);
        continue;
      }

      bodies.Set(stepping.size(), L.body, T_ext_B, out.tau_wheel_Nm);
      stepping.push_back(li);
    }

    // One plant step for every loop that got here, all bodies together (rigid_body_batch.hpp).
    if (stepping.empty()) continue;
    bodies.Resize(stepping.size());  // differs only when a loop stopped during this step
    bodies.Step(dt);
    for (std::size_t b = 0; b < stepping.size(); ++b) {
      Loop& L = loops[stepping[b]];
      const RigidBodyState next = bodies.Get(b);
      if (!next.w_BI_B_rad_s.allFinite() || !next.q_IB.coeffs().allFinite() || !std::isfinite(next.wheel_momentum_Nms)) {
        StopNonFinite(L, t + dt, "the state");  // L.body keeps the last finite state
        continue;
      }
      L.body = next;
    }
  }

  RunSummary summary;
  summary.truth_label = env.truth().Label();
  summary.truth_model_file = env.truth().file();
  summary.steps = steps;
  summary.bdot_gain_resolved = setup.bdot_gain;
  for (Loop& L : loops) {
    L.metrics.Finish(L.body.wheel_momentum_Nms, static_cast<double>(steps) * dt, dt, L.alive);
    if (L.modes && !c.flight.modes.empty()) {
      LoopMetrics& M = L.metrics.metrics;
      M.modes = L.modes->sequencer().history();
      for (const ModeInterval& m : M.modes) {
        if (c.flight.modes[m.mode].law != ModeLaw::kBdot) continue;
        M.detumble_time_s = m.end_s;  // NaN when it never ended
        break;
      }
    }
    summary.loops.push_back(L.metrics.metrics);
  }
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace magsim
