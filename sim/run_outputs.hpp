#pragma once
/// Writers for the files of one run: per-loop CSV logs (streamed, headers with units), summary.json
/// (metrics, penalties and the resolved scenario) and summary.csv (one line per loop).
#include <array>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "sim/atomic_file.hpp"
#include "sim/closed_loop.hpp"
#include "sim/general_format.hpp"
#include "sim/scenario_config.hpp"

namespace magsim {

/// Header of a loop CSV: column names with units.
std::string LoopCsvHeader();

inline constexpr std::size_t kLoopCsvColumns = 23;

/// One row of a loop CSV in the header's order and units (degrees, nT; the rest SI).
std::array<double, kLoopCsvColumns> LoopCsvValues(const LoopSample& s);

/// Streams LoopSample rows into an atomic file, each number with `digits` significant digits as
/// printf("%.*g") prints it (17 digits read back to the same double), formatting into a byte
/// buffer that is written in large blocks.
class LoopCsvWriter {
 public:
  /// mode_names: the configured flight modes; non-empty adds a last column `mode` with the active
  /// mode's name (LoopSample::mode indexes it). Empty: the columns of LoopCsvHeader() only.
  LoopCsvWriter(const std::string& path, int digits, std::vector<std::string> mode_names = {});
  void Write(const LoopSample& s);
  void Commit();

 private:
  static constexpr std::size_t kMaxRowBytes = kLoopCsvColumns * (kMaxGeneralChars + 1) + 1;  // FormatGeneralRow's room
  static constexpr std::size_t kBufferBytes = 1 << 15;  // small: fresh pages are expensive
  void StartBuffer();
  void Flush();
  AtomicOutputFile file_;
  int digits_;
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

void WriteSummaryJson(const ScenarioConfig& config, const RunSummary& summary, std::ostream& out);
/// `magsim run --check`: the loops' models and the resolved configuration, as summary.json would
/// echo them, for a run that has not been made.
void WriteCheckJson(const ScenarioConfig& config, const ScenarioCheck& check, std::ostream& out);
void WriteSummaryCsv(const RunSummary& summary, std::ostream& out);

}  // namespace magsim
