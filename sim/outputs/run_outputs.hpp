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
#include "sim/engine/scenario_config.hpp"

namespace magsim {

/// Header of a loop CSV: column names with units; with sensor_columns the 8 sensor columns follow
/// (m_y_Am2, Bmeas_*_nT, roll/pitch/yaw_est_deg, rods_on).
std::string LoopCsvHeader(bool sensor_columns = false);

inline constexpr std::size_t kLoopCsvColumns = 23;
inline constexpr std::size_t kLoopCsvColumnsWithSensors = kLoopCsvColumns + 8;

/// One row of a loop CSV in the header's order and units (degrees, nT; the rest SI), sensor columns
/// included (the writer drops them when the run has none).
std::array<double, kLoopCsvColumnsWithSensors> LoopCsvValues(const LoopSample& s);

/// Streams LoopSample rows into an atomic file, each number with `digits` significant digits as
/// printf("%.*g") prints it (17 digits read back to the same double), formatting into a byte
/// buffer that is written in large blocks.
class LoopCsvWriter {
 public:
  /// sensor_columns: add the sensor columns (LoopCsvHeader(true)). mode_names: the configured flight
  /// modes; non-empty adds a last column `mode` with the active mode's name (LoopSample::mode indexes
  /// it). Empty: no `mode` column.
  LoopCsvWriter(const std::string& path, int digits, bool sensor_columns = false,
                std::vector<std::string> mode_names = {});
  void Write(const LoopSample& s);
  void Commit();

 private:
  static constexpr std::size_t kMaxRowBytes = kLoopCsvColumnsWithSensors * (kMaxGeneralChars + 1) + 1;  // FormatGeneralRow's room
  static constexpr std::size_t kBufferBytes = 1 << 15;  // small: fresh pages are expensive
  void StartBuffer();
  void Flush();
  AtomicOutputFile file_;
  int digits_;
  std::size_t columns_;
  std::vector<std::string> mode_names_;
  std::size_t max_mode_bytes_{0};  ///< longest name + its comma
  std::vector<char> buffer_;
  std::size_t used_{0};
};

/// The penalties of the `dipole` loop against the `igrf` loop; NaN (and a note saying why) when
/// either loop is missing or did not finish with status ok.
struct Penalties {
  double roll{std::nan("")}, yaw{std::nan("")}, roll_yaw{std::nan("")};
  double dipole_effort{std::nan("")}, dipole_energy{std::nan("")};
  bool available{false};
  std::string note;
};
Penalties ComputePenalties(const RunSummary& summary);
/// The penalties of loop `loop` against loop `reference` (the same rules).
Penalties ComputePenalty(const RunSummary& summary, const std::string& loop, const std::string& reference);
/// Every allocation loop other than `reference` against it, in the loops' order (penalty.reference).
std::vector<std::pair<std::string, Penalties>> ComputeLoopPenalties(const RunSummary& summary, const std::string& reference);

void WriteSummaryJson(const ScenarioConfig& config, const RunSummary& summary, std::ostream& out);
/// `magsim run --check`: the loops' models and the resolved configuration, as summary.json would
/// echo them, for a run that has not been made.
void WriteCheckJson(const ScenarioConfig& config, const ScenarioCheck& check, std::ostream& out);
void WriteSummaryCsv(const RunSummary& summary, std::ostream& out);

}  // namespace magsim
