#pragma once
/// What `magsim run` (and every study or campaign that runs a scenario) writes: the loop logs,
/// summary.json and summary.csv of one run into a directory that is replaced as a whole, and the
/// terminal effort table.
#include <iosfwd>
#include <string>
#include <vector>

#include "sim/engine/closed_loop.hpp"
#include "sim/config/scenario_config.hpp"

namespace magsim {

struct RunOutputs {
  std::vector<std::string> files;  ///< written, in order
  /// Loop logs (files with the loop-log header) of the previous directory that this run did not
  /// write: left from an earlier run with other loops or logging on. Carried over into the new
  /// directory (hard links), but worth a warning.
  std::vector<std::string> stale_logs;
};

/// What a caller sees of a run besides its files (the Python module keeps the logs in memory and
/// polls for Ctrl-C): `rows` receives every logged row as the loop logs do (SI values, layout
/// LoopLogLayout); `progress` is called with the progress display and may throw to stop the run.
struct RunObservers {
  SampleSink rows;
  ProgressSink progress;
};

/// Runs `config` and writes its outputs into a staging directory that then replaces `directory` as a
/// whole (sim/io/output_directory.hpp); the previous directory's other entries are carried over.
/// Throws InputError, or Interrupted after SIGINT/SIGTERM, or what an observer throws (the old
/// directory is then untouched). `show_progress`: a progress display on stderr once the run has
/// taken more than a second.
RunSummary RunAndWrite(const ScenarioConfig& config, const std::string& directory, RunOutputs* outputs = nullptr,
                       bool show_progress = false, const RunObservers& observers = {});

/// The terminal effort table (per loop efforts, saturations, convergence, then penalties).
void PrintEffortTable(const ScenarioConfig& config, const RunSummary& summary, std::ostream& out);

}  // namespace magsim
