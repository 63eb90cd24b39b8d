#include "closed_loop.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <span>

#include <Eigen/Geometry>

#include "control/attitude_command.hpp"
#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "dynamics/disturbances/disturbance.hpp"
#include "dynamics/rigid_body_batch.hpp"
#include "sim/engine/loop.hpp"
#include "sim/engine/loop_builder.hpp"
#include "sim/engine/loop_environment.hpp"
#include "sim/io/general_format.hpp"

namespace magsim {
namespace {

Eigen::Matrix3d InertiaOf(const ScenarioConfig& c) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.spacecraft.inertia_kgm2.data()) *
         c.spacecraft.inertia_scale;
}

LoopExtraColumns ExtraColumns(const ScenarioConfig& c) {
  return {c.sensors.sun_sensor.has_value(), c.sensors.attitude.DeterminesFromVectors(), c.disturbances.SurfaceForces(),
          !c.actuators.wheel};
}

std::vector<std::string> ModeNames(const ScenarioConfig& c) {
  std::vector<std::string> names;
  for (const ModeSpec& m : c.flight.modes) names.push_back(m.name);
  return names;
}

// A loop stops where its numbers stop being finite, before the non-finite values reach its log or
// its metrics (what it wrote and summed so far stays finite), or where its rate leaves
// metrics.max_rate_deg_s (docs/outputs.md says why that bound is physical). Its status says why,
// stopped_at_s when, and its final values stay unmeasured (null).
void StopLoop(Loop& L, double t_s, const char* status, const std::string& what) {
  L.alive = false;
  LoopMetrics& M = L.metrics.metrics;
  M.status = status;
  M.stopped_at_s = t_s;
  M.message = what + " at t = " + std::to_string(t_s) + " s; the loop stopped there and its metrics cover the run up to that step";
}

// A rate in a message: four significant digits say enough about a loop that is spinning away.
std::string RateText(double deg_s) {
  char text[32];
  FormatGeneral(text, deg_s, 4)[0] = '\0';
  return text;
}

void StopNonFinite(Loop& L, double t_s, const std::string& what) { StopLoop(L, t_s, "non_finite", what + " became non-finite"); }

constexpr const char* kNonFiniteOutputs = "the commanded torque or the actuator outputs";

bool FiniteCommandAndOutputs(const LawOutput& law, const ActuatorOutput& out) {
  return law.T_c_B_Nm.allFinite() && out.tau_B_Nm.allFinite() && out.m_B_Am2.allFinite() && std::isfinite(out.tau_wheel_Nm);
}

// Everything a run builds before its first step; each part validates itself (InputError).
class Simulation {
 public:
  Simulation(const ScenarioConfig& c, const SampleSink& sink)
      : c_(c),
        sink_(sink),
        inertia_(InertiaOf(c)),
        plant_(inertia_),
        environment_(c),
        schedule_(c.commands),
        bodies_(plant_),
        steps_(c.StepCount()),
        control_ratio_(c.StepsPerControlSample()),
        log_ratio_(sink ? c.StepsPerLogSample() : 0),
        max_rate_squared_(c.metrics.max_rate_rad_s * c.metrics.max_rate_rad_s) {
    LogLayout layout;
    columns_ = DeclareLoopColumns(layout, c.SensorColumns(), ModeNames(c), ExtraColumns(c));
    row_.assign(layout.width(), 0.0);
    LoopBuildContext build{c, environment_, InitialBodyState(c, environment_.orbit()), inertia_};
    if (c.FliesFlightModes()) {
      bdot_gain_ = ResolveBdotGain(c, environment_.orbit(), inertia_, environment_.truth());
      build.bdot_gain = bdot_gain_;
      build.mean_motion_rad_s = EpochMeanMotion_rad_s(environment_.orbit());
    }
    loops_.reserve(c.loops.size());
    for (std::size_t i = 0; i < c.loops.size(); ++i) loops_.push_back(MakeLoop(build, i));
    disturbances_ = MakeDisturbances(c, environment_, inertia_);
    T_sources_B_.fill(Eigen::Vector3d::Zero());
    if (columns_.disturbances) {  // per-source torques: log columns and statistics
      for (Loop& L : loops_) {
        for (const DisturbanceEntry& d : kDisturbances) L.metrics.metrics.disturbance_torques.push_back({std::string(d.name)});
      }
      for (const DisturbanceStage& d : disturbances_) {
        for (Loop& L : loops_) L.metrics.metrics.disturbance_torques[d.source].on = true;
      }
    }
    stepping_.reserve(loops_.size());
  }

  long long steps() const { return steps_; }
  const std::vector<Loop>& loops() const { return loops_; }
  const LoopEnvironment& environment() const { return environment_; }
  double bdot_gain() const { return bdot_gain_; }

  /// Step k: the environment, then every loop that is still flying, then one plant step for them all.
  void Step(long long k) {
    const long long step_in_period = k % control_ratio_;
    const bool control_sample = step_in_period == 0;
    environment_.Update(k, control_sample);
    const double t = environment_.time_s();
    const Eigen::Vector3d command = schedule_.At(t);
    const bool log_now = log_ratio_ > 0 && k % log_ratio_ == 0;

    std::size_t alive = 0;
    for (const Loop& L : loops_) alive += L.alive;
    bodies_.Resize(alive);  // a no-op unless a loop stopped
    stepping_.clear();
    for (std::size_t li = 0; li < loops_.size(); ++li) {
      if (loops_[li].alive) StepLoop(li, k == steps_, control_sample, step_in_period, log_now, t, command);
    }
    // One plant step for every loop that got here, all bodies together (rigid_body_batch.hpp).
    if (stepping_.empty()) return;
    bodies_.Resize(stepping_.size());  // differs only when a loop stopped during this step
    bodies_.Step(c_.step_s);
    for (std::size_t b = 0; b < stepping_.size(); ++b) {
      Loop& L = loops_[stepping_[b]];
      const RigidBodyState next = bodies_.Get(b);
      if (!next.w_BI_B_rad_s.allFinite() || !next.q_IB.coeffs().allFinite() || !std::isfinite(next.wheel_momentum_Nms)) {
        StopNonFinite(L, t + c_.step_s, "the state");  // L.body keeps the last finite state
        continue;
      }
      if (next.w_BI_B_rad_s.squaredNorm() > max_rate_squared_) {  // L.body keeps the last state within the bound
        StopLoop(L, t + c_.step_s, "rate_bound",
                 "|w_BI_B| = " + RateText(next.w_BI_B_rad_s.norm() * kRadToDeg) +
                     " deg/s left metrics.max_rate_deg_s = " + FormatDouble(c_.metrics.max_rate_rad_s * kRadToDeg));
        continue;
      }
      L.body = next;
    }
  }

  RunSummary Finish() {
    RunSummary summary;
    summary.truth_label = environment_.truth().Label();
    summary.truth_model_file = environment_.truth().file();
    summary.steps = steps_;
    summary.bdot_gain_resolved = bdot_gain_;
    for (Loop& L : loops_) {
      L.metrics.Finish(L.body.wheel_momentum_Nms, static_cast<double>(steps_) * c_.step_s, c_.step_s, L.alive);
      if (L.modes && !c_.flight.modes.empty()) {
        LoopMetrics& M = L.metrics.metrics;
        M.modes = L.modes->sequencer().history();
        for (const ModeInterval& m : M.modes) {
          if (c_.flight.modes[m.mode].law->role != LawRole::kDetumble) continue;
          M.detumble_time_s = m.end_s;  // NaN when it never ended
          break;
        }
      }
      if (L.estimation) L.metrics.metrics.estimation = L.estimation->metrics;
      summary.loops.push_back(L.metrics.metrics);
    }
    return summary;
  }

 private:
  void StepLoop(std::size_t li, bool last, bool control_sample, long long step_in_period, bool log_now, double t,
                const Eigen::Vector3d& command) {
    Loop& L = loops_[li];
    const OrbitSample& sample = environment_.sample();
    // The truth of this loop: attitude relative to O and the true field in body axes.
    const Eigen::Matrix3d R_BI = L.body.q_IB.conjugate().toRotationMatrix();
    const Eigen::Matrix3d R_BO = R_BI * sample.R_OI.transpose();
    const EulerAngles321 angles = Euler321From_R_BO(R_BO);
    const Eigen::Vector3d attitude(angles.roll_rad, angles.pitch_rad, angles.yaw_rad);
    const Eigen::Vector3d B_true_B = R_BI * environment_.B_true_I_T();
    const Eigen::Vector3d error = L.metrics.ObserveAttitude(t, command, attitude, L.body.wheel_momentum_Nms);

    if (last) {  // the final instant: its state and error, nothing applied after it
      L.metrics.RecordFinal(attitude, error);
      if (log_now) Log(li, t, attitude, B_true_B, R_BO, nullptr);
      return;
    }
    if (control_sample) {
      const Eigen::Vector3d& m_on = L.rods_off_when_sampling ? no_rod_field_ : L.m_delivered_B_Am2;
      const double nu = environment_.illuminated_fraction();
      if (columns_.sun) sun_B_ = R_BI * environment_.sun_direction_I();  // read by the sun sensor only
      L.Sample({attitude, R_BI, sample.R_OI, R_BO, L.body.w_BI_B_rad_s, environment_.w_OI_O_rad_s(), B_true_B,
                L.body.wheel_momentum_Nms, m_on, t, sun_B_, nu},
               command, t);
      if (L.estimation) L.ObserveEstimate(L.body.w_BI_B_rad_s, nu);
    }
    const ActuatorOutput out = L.Actuate(B_true_B, step_in_period);
    // Non-finite commands or outputs stop the loop before they reach its log; between log rows the
    // effort sums below, which add |T_c|, |τ|, |m| and |τ_w|, catch them at no extra cost.
    if (log_now && !FiniteCommandAndOutputs(L.law_output, out)) {
      StopNonFinite(L, t, kNonFiniteOutputs);
      return;
    }
    L.m_delivered_B_Am2 = out.m_B_Am2;
    Eigen::Vector3d T_ext_B = out.T_mag_B_Nm;
    if (!disturbances_.empty()) {  // nothing to build for a run without disturbances
      const DisturbanceInputs disturbance_inputs{R_BI,
                                                 sample.r_I_m,
                                                 B_true_B,
                                                 environment_.v_I_m_s(),
                                                 environment_.sun().r_Sun_I_m,
                                                 environment_.illuminated_fraction(),
                                                 t,
                                                 environment_.sun_direction_I(),
                                                 environment_.sun_distance_m()};
      for (const DisturbanceStage& d : disturbances_) {
        const Eigen::Vector3d T_B = d.stage->Torque_B_Nm(disturbance_inputs);
        T_ext_B += T_B;
        if (columns_.disturbances) T_sources_B_[d.source] = T_B;
      }
    }
    if (log_now) Log(li, t, attitude, B_true_B, R_BO, &out);
    if (!L.metrics.Accumulate(L.law_output.T_c_B_Nm, L.allocation.m_B_Am2, out, L.allocation.near_singular, c_.step_s, L.mode())) {
      StopNonFinite(L, t, FiniteCommandAndOutputs(L.law_output, out) ? "an effort integral" : kNonFiniteOutputs);
      return;
    }
    if (columns_.disturbances) L.metrics.AccumulateDisturbances(T_sources_B_, c_.step_s);
    bodies_.Set(stepping_.size(), L.body, T_ext_B, out.tau_wheel_Nm);
    stepping_.push_back(li);
  }

  void Log(std::size_t li, double t, const Eigen::Vector3d& attitude, const Eigen::Vector3d& B_true_B,
           const Eigen::Matrix3d& R_BO, const ActuatorOutput* out) {
    const Loop& L = loops_[li];
    // The rate relative to O, only on a log row: w_BO_B = w_BI_B − R_BO w_OI_O (docs/conventions.md).
    const Eigen::Vector3d w_BO_B = L.body.w_BI_B_rad_s - R_BO * environment_.w_OI_O_rad_s();
    const std::span<const Eigen::Vector3d> T_sources =
        out ? std::span<const Eigen::Vector3d>(T_sources_B_) : std::span<const Eigen::Vector3d>();
    if (columns_.sun) {
      const Eigen::Matrix3d R_BI = L.body.q_IB.conjugate().toRotationMatrix();
      L.Record(columns_, t, attitude, B_true_B, w_BO_B, out, row_.data(), T_sources, R_BI * environment_.sun_direction_I(),
               environment_.illuminated_fraction());
    } else {
      L.Record(columns_, t, attitude, B_true_B, w_BO_B, out, row_.data(), T_sources);
    }
    sink_(li, LogRow(row_.data(), row_.size()));
  }

  const ScenarioConfig& c_;
  SampleSink sink_;
  Eigen::Matrix3d inertia_;
  RigidBodyPlant plant_;
  LoopEnvironment environment_;
  CommandSchedule schedule_;
  std::vector<Loop> loops_;
  std::vector<DisturbanceStage> disturbances_;  ///< the registry's sources that are on, in its order
  /// This step's torque of every source (zero when off), for the log columns and the statistics.
  std::array<Eigen::Vector3d, kDisturbances.size()> T_sources_B_;
  RigidBodyBatch bodies_;
  std::vector<std::size_t> stepping_;  ///< the loops whose bodies are in `bodies_` this step
  LoopColumns columns_;
  std::vector<double> row_;            ///< the log row being recorded
  const Eigen::Vector3d no_rod_field_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d sun_B_{Eigen::Vector3d::Zero()};  ///< the true Sun in B of the loop being sampled
  long long steps_;
  long long control_ratio_;
  long long log_ratio_;
  double max_rate_squared_;            ///< metrics.max_rate_deg_s squared [rad²/s²] (inf: no bound)
  double bdot_gain_{std::nan("")};
};

}  // namespace

LogLayout LoopLogLayout(const ScenarioConfig& c) {
  LogLayout layout;
  DeclareLoopColumns(layout, c.SensorColumns(), ModeNames(c), ExtraColumns(c));
  return layout;
}

LoopColumns LoopLogColumns(const ScenarioConfig& c) {
  LogLayout layout;
  return DeclareLoopColumns(layout, c.SensorColumns(), ModeNames(c), ExtraColumns(c));
}

double PenaltyPercent(double e_model, double e_reference) {
  return e_reference != 0.0 ? 100.0 * (e_model - e_reference) / e_reference : std::nan("");
}

ScenarioCheck CheckScenario(const ScenarioConfig& c) {
  const Simulation setup(c, {});
  ScenarioCheck check{setup.environment().truth().Label(), setup.environment().truth().file(), {}, setup.bdot_gain()};
  for (const Loop& L : setup.loops()) check.loop_models.push_back(L.metrics.metrics.model_label);
  return check;
}

RunSummary RunClosedLoop(const ScenarioConfig& c, const SampleSink& sink, const ProgressSink& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  Simulation simulation(c, sink);
  for (long long k = 0; k <= simulation.steps(); ++k) {
    if (progress && k % kProgressIntervalSteps == 0) progress(k);
    simulation.Step(k);
  }
  RunSummary summary = simulation.Finish();
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace magsim
