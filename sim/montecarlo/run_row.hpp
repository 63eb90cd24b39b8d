#pragma once
/// One campaign run → one runs.csv row. Rows are formatted only with FormatDouble (shortest
/// round-trip text) and carry nothing that depends on the machine, thread or time, so the same run
/// gives byte-identical rows whatever the thread count, shard split or resume point.
#include <string>
#include <vector>

#include "sim/montecarlo/campaign_spec.hpp"

namespace magsim::mc {

/// The runs.csv header: index, seed, one column per dispersion, the simulated inclination, per-loop
/// metrics (<loop>_status, _converged, efforts, dipole effort/energy, saturation/singular counts),
/// the five dipole-vs-igrf penalties, then status and message.
std::string RunsCsvHeader(const CampaignSpec& spec);

/// Runs `run_index` and returns its row (no newline). Never throws for a failing run: a scenario
/// that throws gives status "error" with the exception text, a non-finite loop "non_finite".
/// `log_dir` non-empty: per-loop logs and the run's summary.json go there (magsim run's writer).
std::string ExecuteRun(const CampaignSpec& spec, long long run_index, const std::string& log_dir = "");

/// RFC 4180 splitting of one CSV line (quoted fields may hold commas and doubled quotes).
std::vector<std::string> SplitCsvLine(const std::string& line);

/// SplitCsvLine, then a check that the row has as many fields as the header (`columns`): the readers of
/// runs.csv and the journal call it before any column is addressed. Throws InputError
/// "<where>: expected N columns, found K" (`where` is "file:line").
std::vector<std::string> SplitCsvRow(const std::string& line, std::size_t columns, const std::string& where);

/// Run index of a row (its first field); -1 if it is not a number.
long long RowIndex(const std::string& row);

}  // namespace magsim::mc
