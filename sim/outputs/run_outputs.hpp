#pragma once
/// Writers for the files of one run: per-loop CSV logs (streamed, headers with units), summary.json
/// (metrics, penalties and the resolved scenario) and summary.csv (one line per loop).
#include <array>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "sim/io/atomic_file.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/io/general_format.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/engine/log_layout.hpp"
#include "sim/engine/loop.hpp"

namespace magsim {

/// The first line of every loop log up to the paper configuration's 23 columns (the sensor and
/// mode columns only extend it): how a directory's earlier loop logs are recognised.
std::string LoopCsvHeaderPrefix();

/// Streams log rows (LogLayout's columns, SI values) into an atomic file, each number scaled to its
/// column's unit and written with `digits` significant digits as printf("%.*g") prints it (17 digits
/// read back to the same double), formatting into a byte buffer that is written in large blocks.
class LoopCsvWriter {
 public:
  LoopCsvWriter(const std::string& path, const LogLayout& layout, int digits);
  void Write(LogRow row);
  void Commit();

 private:
  static constexpr std::size_t kBufferBytes = 1 << 15;  // small: fresh pages are expensive
  void StartBuffer();
  void Flush();
  AtomicOutputFile file_;
  LogLayout layout_;
  std::vector<double> scales_;
  std::vector<double> scaled_;
  int digits_;
  std::size_t max_row_bytes_{0};
  std::vector<char> buffer_;
  std::size_t used_{0};
};

/// The penalties of one loop against another, 100 (E_loop − E_other)/E_other per effort metric; NaN
/// (and a note saying why) when either loop is missing or did not finish with status ok.
struct Penalties {
  double roll{std::nan("")}, yaw{std::nan("")}, roll_yaw{std::nan("")};
  double dipole_effort{std::nan("")}, dipole_energy{std::nan("")};
  bool available{false};
  std::string note;
};
/// The penalties of loop `loop` against loop `reference`.
Penalties ComputePenalty(const RunSummary& summary, const std::string& loop, const std::string& reference);
/// Every allocation loop other than `reference` against it, in the loops' order (penalty.reference).
std::vector<std::pair<std::string, Penalties>> ComputeLoopPenalties(const RunSummary& summary, const std::string& reference);
/// The first of ComputeLoopPenalties (the headline penalty: summary.json's `penalty_percent`, the MC
/// columns penalty_*_pct), with its loop's name; an unavailable penalty with a note when there is none.
std::pair<std::string, Penalties> HeadlinePenalty(const RunSummary& summary, const std::string& reference);
/// The first loop with actuation ideal; empty when there is none.
std::string IdealLoopName(const RunSummary& summary);
/// Every allocation loop (the reference too) against the ideal loop; empty without one. Its
/// "penalties" are the cost of flying rods and a wheel instead of the ideal torque.
std::vector<std::pair<std::string, Penalties>> ComputeIdealPenalties(const RunSummary& summary);

/// A loop's pointing-tolerance, peak and saturation figures (docs/outputs.md) as summary.json,
/// summary.csv and the Monte Carlo runs.csv name them; NaN where a figure does not exist (null/blank).
inline constexpr std::array<const char*, 10> kSettleCsvColumns = {
    "stopped_at_s",          "settle_time_s",        "time_in_tolerance_fraction", "max_error_after_settle_deg",
    "rms_error_after_settle_deg", "peak_dipole_commanded_Am2", "peak_dipole_applied_Am2", "rod_saturated_time_s",
    "peak_wheel_momentum_Nms", "wheel_saturated_time_s"};
std::array<double, kSettleCsvColumns.size()> SettleValues(const LoopMetrics& loop);

/// One mode's effort integrals, each column prefixed by "<mode>_" in the CSV files.
inline constexpr std::array<const char*, 7> kModeEffortCsvColumns = {
    "active_time_s", "effort_x_Nms", "effort_y_Nms", "effort_z_Nms", "dipole_effort_Am2s", "dipole_energy_A2m4s",
    "wheel_effort_Nms"};
std::array<double, kModeEffortCsvColumns.size()> ModeEffortValues(const ModeEffort& effort);

void WriteSummaryJson(const ScenarioConfig& config, const RunSummary& summary, std::ostream& out);
/// `magsim run --check`: the loops' models and the resolved configuration, as summary.json would
/// echo them, for a run that has not been made.
void WriteCheckJson(const ScenarioConfig& config, const ScenarioCheck& check, std::ostream& out);
void WriteSummaryCsv(const RunSummary& summary, std::ostream& out);

}  // namespace magsim
