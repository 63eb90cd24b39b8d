#include "run_row.hpp"

#include <cmath>
#include <cstring>
#include <exception>
#include <map>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "sim/io/csv.hpp"
#include "sim/io/general_format.hpp"
#include "sim/io/interrupt.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/montecarlo/sampling.hpp"
#include "sim/outputs/run_writer.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/config/scenario_config.hpp"

namespace magsim::mc {
namespace {

constexpr const char* kLoopColumns[] = {"status",          "converged",           "effort_roll_Nms",
                                        "effort_pitch_Nms", "effort_yaw_Nms",     "dipole_effort_Am2s",
                                        "dipole_energy_A2m4s", "rod_saturated_steps", "near_singular_steps"};
constexpr const char* kPenaltyColumns[] = {"penalty_roll_pct", "penalty_yaw_pct", "penalty_roll_yaw_pct",
                                           "penalty_dipole_effort_pct", "penalty_dipole_energy_pct"};
constexpr const char* kIdealPenaltyPrefix = "_penalty_vs_ideal_";  // <loop>_penalty_vs_ideal_roll_pct, ...

// One line per row (the journal relies on it) and quoting only where CSV needs it (sim/io/csv.hpp).
std::string Join(const std::vector<std::string>& fields) {
  const std::vector<CsvCell> cells(fields.begin(), fields.end());
  std::string line = CsvLine(cells);
  line.pop_back();  // the row without its '\n': the callers add the line end
  return line;
}

// A number as its shortest round-trip text; empty where it does not exist (NaN) or is infinite.
std::string Cell(double value) { return std::isfinite(value) ? FormatDouble(value) : ""; }

// The columns after index, seed and the dispersions, in order. The legacy block comes first (per loop
// kLoopColumns, the headline penalties, the detumble times), then per loop the tolerance, peak and
// saturation figures and its per-mode efforts, then the penalties of every allocation loop against
// penalty.reference and against the ideal loop.
std::vector<std::string> MetricColumns(const CampaignSpec& spec) {
  std::vector<std::string> h = {"inclination_deg"};
  for (const auto& loop : spec.loop_names) {
    for (const char* c : kLoopColumns) h.push_back(loop + "_" + c);
  }
  for (const char* c : kPenaltyColumns) h.push_back(c);
  if (spec.has_modes) {  // flight modes: end of each loop's first bdot mode, empty if it never ended
    for (const auto& loop : spec.loop_names) h.push_back(loop + "_detumble_time_s");
  }
  for (const auto& loop : spec.loop_names) {
    for (const char* c : kSettleCsvColumns) h.push_back(loop + "_" + c);
    for (const auto& mode : spec.mode_names) {
      for (const char* c : kModeEffortCsvColumns) h.push_back(loop + "_" + mode + "_" + c);
    }
  }
  for (const auto& loop : spec.compared_loops) {
    for (const char* c : kPenaltyColumns) h.push_back(loop + "_" + c);
  }
  if (!spec.ideal_loop.empty()) {
    for (const auto& loop : spec.allocation_loops) {
      for (const char* c : kPenaltyColumns) h.push_back(loop + kIdealPenaltyPrefix + (c + std::strlen("penalty_")));
    }
  }
  return h;
}

// The five penalties into the columns <prefix><metric>_pct, when they were computed; an undefined one
// (a reference effort of 0) stays empty, as when unavailable.
void PutPenalties(std::map<std::string, std::string>& cells, const std::string& prefix, const Penalties& p) {
  if (!p.available) return;
  const double values[] = {p.roll, p.yaw, p.roll_yaw, p.dipole_effort, p.dipole_energy};
  for (std::size_t i = 0; i < std::size(values); ++i) {
    cells[prefix + (kPenaltyColumns[i] + std::strlen("penalty_"))] = Cell(values[i]);
  }
}

// The metric cells of one finished run, by column name.
void PutRunMetrics(const CampaignSpec& spec, const RunSummary& summary, std::map<std::string, std::string>& cells,
                   std::string& status, std::string& message) {
  for (const std::string& loop : spec.loop_names) {
    for (const LoopMetrics& m : summary.loops) {
      if (m.name != loop) continue;
      const std::string p = loop + "_";
      cells[p + "status"] = m.status;
      cells[p + "converged"] = std::string(1, m.converged ? '1' : '0');
      cells[p + "effort_roll_Nms"] = FormatDouble(m.effort_applied_Nms.x());
      cells[p + "effort_pitch_Nms"] = FormatDouble(m.effort_applied_Nms.y());
      cells[p + "effort_yaw_Nms"] = FormatDouble(m.effort_applied_Nms.z());
      cells[p + "dipole_effort_Am2s"] = FormatDouble(m.dipole_effort_Am2s);
      cells[p + "dipole_energy_A2m4s"] = FormatDouble(m.dipole_energy_A2m4s);
      cells[p + "rod_saturated_steps"] = std::to_string(m.rod_saturated_steps);
      cells[p + "near_singular_steps"] = std::to_string(m.near_singular_steps);
      cells[p + "detumble_time_s"] = Cell(m.detumble_time_s);
      const auto settle = SettleValues(m);
      for (std::size_t i = 0; i < settle.size(); ++i) cells[p + kSettleCsvColumns[i]] = Cell(settle[i]);
      for (const ModeEffort& e : m.mode_efforts) {
        const auto values = ModeEffortValues(e);
        for (std::size_t i = 0; i < values.size(); ++i) cells[p + e.mode + "_" + kModeEffortCsvColumns[i]] = Cell(values[i]);
      }
      if (m.status != "ok" && status == "ok") {
        status = m.status;
        message = m.name + ": " + m.message;
      }
    }
  }
  PutPenalties(cells, "penalty_", HeadlinePenalty(summary, spec.penalty_reference).second);
  for (const std::string& loop : spec.compared_loops) {
    PutPenalties(cells, loop + "_penalty_", ComputePenalty(summary, loop, spec.penalty_reference));
  }
  if (!spec.ideal_loop.empty()) {
    for (const std::string& loop : spec.allocation_loops) {
      PutPenalties(cells, loop + kIdealPenaltyPrefix, ComputePenalty(summary, loop, spec.ideal_loop));
    }
  }
}

}  // namespace

std::string RunsCsvHeader(const CampaignSpec& spec) {
  std::vector<std::string> h = {"index", "seed"};
  for (const auto& d : spec.dispersions) h.push_back(d.name);
  const std::vector<std::string> metrics = MetricColumns(spec);
  h.insert(h.end(), metrics.begin(), metrics.end());
  h.push_back("status");
  h.push_back("message");
  return Join(h);
}

std::string ExecuteRun(const CampaignSpec& spec, long long run_index, const std::string& log_dir) {
  const RunDraw draw = DrawRun(spec, run_index);
  // index, seed and the dispersions by position (a dispersion may have any name), the rest by name.
  std::vector<std::string> f = {std::to_string(run_index), std::to_string(draw.seed)};
  f.insert(f.end(), draw.values.begin(), draw.values.end());
  std::map<std::string, std::string> cells;
  std::string status;
  std::string message;
  try {
    // The run's seed seeds every sensor noise stream (first, so a dispersion of `seed` still wins).
    std::vector<std::string> sets = {"seed=" + std::to_string(draw.seed)};
    sets.insert(sets.end(), draw.overrides.begin(), draw.overrides.end());
    if (log_dir.empty()) sets.push_back("output.log_interval_s=0");  // per-run logs only when asked
    const ScenarioConfig config = LoadScenarioConfig(spec.base_path, sets);
    cells["inclination_deg"] = FormatDouble(config.orbit.circular.inclination_rad * kRadToDeg);
    // A signal stops the run at its next progress point (sim/io/interrupt.hpp); the run is then not
    // a row of the journal.
    const auto stop_if_interrupted = [&](long long k) {
      ThrowIfInterrupted("run " + std::to_string(run_index) + " stopped at step " + std::to_string(k));
    };
    const RunSummary summary =
        log_dir.empty() ? RunClosedLoop(config, {}, stop_if_interrupted) : RunAndWrite(config, log_dir);
    status = "ok";
    PutRunMetrics(spec, summary, cells, status, message);
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    status = "error";
    message = e.what();
  }
  for (const std::string& column : MetricColumns(spec)) f.push_back(cells[column]);
  f.push_back(status);
  f.push_back(message);
  return Join(f);
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<std::string> SplitCsvRow(const std::string& line, std::size_t columns, const std::string& where) {
  std::vector<std::string> fields = SplitCsvLine(line);
  if (fields.size() != columns) {
    throw InputError(where + ": expected " + std::to_string(columns) + " columns, found " +
                     std::to_string(fields.size()));
  }
  return fields;
}

long long RowIndex(const std::string& row) {
  const auto comma = row.find(',');
  const std::string first = row.substr(0, comma);
  if (first.empty() || first.find_first_not_of("0123456789") != std::string::npos || first.size() > 18) return -1;
  return std::stoll(first);
}

}  // namespace magsim::mc
