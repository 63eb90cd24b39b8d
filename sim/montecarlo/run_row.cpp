#include "run_row.hpp"

#include <cmath>
#include <exception>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "sim/io/csv.hpp"
#include "sim/io/general_format.hpp"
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

// One line per row (the journal relies on it) and quoting only where CSV needs it (sim/io/csv.hpp).
std::string Join(const std::vector<std::string>& fields) {
  const std::vector<CsvCell> cells(fields.begin(), fields.end());
  std::string line = CsvLine(cells);
  line.pop_back();  // the row without its '\n': the callers add the line end
  return line;
}

}  // namespace

std::string RunsCsvHeader(const CampaignSpec& spec) {
  std::vector<std::string> h = {"index", "seed"};
  for (const auto& d : spec.dispersions) h.push_back(d.name);
  h.push_back("inclination_deg");
  for (const auto& loop : spec.loop_names) {
    for (const char* c : kLoopColumns) h.push_back(loop + "_" + c);
  }
  for (const char* c : kPenaltyColumns) h.push_back(c);
  if (spec.has_modes) {  // flight modes: end of each loop's first bdot mode, empty if it never ended
    for (const auto& loop : spec.loop_names) h.push_back(loop + "_detumble_time_s");
  }
  h.push_back("status");
  h.push_back("message");
  return Join(h);
}

std::string ExecuteRun(const CampaignSpec& spec, long long run_index, const std::string& log_dir) {
  const RunDraw draw = DrawRun(spec, run_index);
  std::vector<std::string> f = {std::to_string(run_index), std::to_string(draw.seed)};
  f.insert(f.end(), draw.values.begin(), draw.values.end());
  const std::size_t metrics_begin = f.size();
  const std::size_t detumble_columns = spec.has_modes ? spec.loop_names.size() : 0;
  f.resize(metrics_begin + 1 + spec.loop_names.size() * std::size(kLoopColumns) + std::size(kPenaltyColumns) +
           detumble_columns + 2);
  std::string& status = f[f.size() - 2];
  std::string& message = f.back();
  try {
    // The run's seed seeds every sensor noise stream (first, so a dispersion of `seed` still wins).
    std::vector<std::string> sets = {"seed=" + std::to_string(draw.seed)};
    sets.insert(sets.end(), draw.overrides.begin(), draw.overrides.end());
    if (log_dir.empty()) sets.push_back("output.log_interval_s=0");  // per-run logs only when asked
    const ScenarioConfig config = LoadScenarioConfig(spec.base_path, sets);
    f[metrics_begin] = FormatDouble(config.orbit.circular.inclination_rad * kRadToDeg);
    const RunSummary summary = log_dir.empty() ? RunClosedLoop(config) : RunAndWrite(config, log_dir);
    status = "ok";
    for (std::size_t l = 0; l < spec.loop_names.size(); ++l) {
      for (const LoopMetrics& m : summary.loops) {
        if (m.name != spec.loop_names[l]) continue;
        std::size_t c = metrics_begin + 1 + l * std::size(kLoopColumns);
        f[c++] = m.status;
        f[c++] = std::string(1, m.converged ? '1' : '0');
        for (int axis = 0; axis < 3; ++axis) f[c++] = FormatDouble(m.effort_applied_Nms[axis]);
        f[c++] = FormatDouble(m.dipole_effort_Am2s);
        f[c++] = FormatDouble(m.dipole_energy_A2m4s);
        f[c++] = std::to_string(m.rod_saturated_steps);
        f[c++] = std::to_string(m.near_singular_steps);
        if (detumble_columns > 0 && std::isfinite(m.detumble_time_s)) {
          f[f.size() - 2 - detumble_columns + l] = FormatDouble(m.detumble_time_s);
        }
        if (m.status != "ok" && status == "ok") {
          status = m.status;
          message = m.name + ": " + m.message;
        }
      }
    }
    const Penalties p = ComputePenalties(summary);
    if (p.available) {
      std::size_t c = f.size() - 2 - detumble_columns - std::size(kPenaltyColumns);
      // An igrf effort of 0 leaves a penalty undefined (NaN): its cell stays empty, as when unavailable.
      for (double v : {p.roll, p.yaw, p.roll_yaw, p.dipole_effort, p.dipole_energy}) {
        f[c++] = std::isfinite(v) ? FormatDouble(v) : "";
      }
    }
  } catch (const std::exception& e) {
    status = "error";
    message = e.what();
  }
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
