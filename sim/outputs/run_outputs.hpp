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
