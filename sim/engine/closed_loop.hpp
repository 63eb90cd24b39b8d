#pragma once
/// The closed-loop simulation of paper Section 4.5: K loops (ideal, dipole, igrf, mag, … as configured)
/// flying the same orbit, epoch, command schedule and controller. Per integration step the
/// environment (orbit, Earth rotation, TRUE field; sim/engine/loop_environment.hpp) is computed once
/// and shared; each loop then runs its stages (sim/engine/loop.hpp): at control samples its flight
/// software (sense → estimate → field → mode/law → allocate, held until the next sample), then per
/// step actuate, disturb, record, and one RK4 step of all loops' bodies together.
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/config/scenario_config.hpp"
#include "sim/engine/log_layout.hpp"
#include "sim/engine/loop.hpp"
#include "sim/engine/loop_metrics.hpp"

namespace magsim {

struct RunSummary {
  std::vector<LoopMetrics> loops;
  std::string truth_label;
  std::string truth_model_file;
  long long steps{0};
  double wall_time_s{0.0};
  double bdot_gain_resolved{std::nan("")};  ///< the B-dot gain flown (k* when avanzini_giulietti); NaN without bdot
};

/// The columns of every loop log of `config` (sim/engine/loop.hpp DeclareLoopColumns), and the slots
/// of its columns in a row.
LogLayout LoopLogLayout(const ScenarioConfig& config);
LoopColumns LoopLogColumns(const ScenarioConfig& config);

/// Called for every logged row (LoopLogLayout's columns, SI values); loop_index follows the
/// configuration's `loops` order. The row is valid during the call only.
using SampleSink = std::function<void(std::size_t loop_index, LogRow row)>;

/// Called every kProgressIntervalSteps steps with the number of steps done (for a progress display,
/// and as the safe point where a signal stops a run: 4096 steps are a few milliseconds of a
/// three-loop run).
using ProgressSink = std::function<void(long long steps_done)>;
inline constexpr long long kProgressIntervalSteps = 1 << 12;

/// Runs the scenario. Throws InputError for unusable configurations (missing files, dates outside a
/// model's validity, non-physical inertia). `sink` and `progress` may be empty.
RunSummary RunClosedLoop(const ScenarioConfig& config, const SampleSink& sink = {}, const ProgressSink& progress = {});

/// What a run would use, found without running it: every check RunClosedLoop makes before its
/// first step (model files, validity over the whole run, inertia, gains, actuator limits).
struct ScenarioCheck {
  std::string truth_label;
  std::string truth_model_file;
  std::vector<std::string> loop_models;  ///< per loop, its model's label ("ideal ..." for the ideal loop)
  double bdot_gain_resolved{std::nan("")};  ///< as RunSummary
};
/// Throws InputError exactly where RunClosedLoop would.
ScenarioCheck CheckScenario(const ScenarioConfig& config);

/// 100 (E_dipole − E_igrf) / E_igrf, NaN when E_igrf = 0.
double PenaltyPercent(double e_model, double e_reference);

}  // namespace magsim
