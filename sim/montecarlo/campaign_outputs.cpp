#include "campaign_outputs.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/csv.hpp"
#include "sim/io/general_format.hpp"
#include "sim/io/json_writer.hpp"
#include "sim/io/yaml_document.hpp"
#include "sim/montecarlo/run_row.hpp"
#include "sim/montecarlo/statistics.hpp"

namespace magsim::mc {
namespace {

namespace fs = std::filesystem;

constexpr int kHistogramBins = 40;
const std::vector<std::string> kPenalties = {"penalty_roll_pct", "penalty_yaw_pct", "penalty_roll_yaw_pct",
                                             "penalty_dipole_effort_pct", "penalty_dipole_energy_pct"};
// The parsed rows, addressed by column name. The readers (journal, merge) have checked every row's
// field count against the header with file:line messages; a row that still does not fit, or a column
// the header lacks, is an error here rather than an out-of-range access.
class Table {
 public:
  Table(const std::string& header, const std::map<long long, std::string>& rows) : names_(SplitCsvLine(header)) {
    for (const auto& [index, row] : rows) {
      rows_.push_back(SplitCsvRow(row, names_.size(), "run " + std::to_string(index)));
    }
  }
  bool HasColumn(const std::string& name) const { return Column(name) >= 0; }
  const std::string& Get(std::size_t row, const std::string& name) const {
    const int column = Column(name);
    if (column < 0) throw InputError("runs.csv header has no column " + QuoteForMessage(name));
    return rows_.at(row)[static_cast<std::size_t>(column)];
  }
  std::size_t size() const { return rows_.size(); }

 private:
  int Column(const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
  std::vector<std::string> names_;
  std::vector<std::vector<std::string>> rows_;
};

// The loops of runs.csv in order (the <loop>_status columns) and the headline pair: the first loop
// with penalty columns against penalty.reference (what the unprefixed penalty_* columns compare).
struct Roles {
  std::vector<std::string> loops;
  std::string headline;   // empty when no loop is compared
  std::string reference;  // empty when the header does not have its status column
};

Roles RolesOf(const Table& t, const std::string& header, const std::string& reference) {
  Roles roles;
  const std::string suffix = "_status";
  for (const std::string& column : SplitCsvLine(header)) {
    if (column.size() > suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0) {
      roles.loops.push_back(column.substr(0, column.size() - suffix.size()));
    }
  }
  for (const std::string& loop : roles.loops) {
    if (roles.headline.empty() && t.HasColumn(loop + "_penalty_roll_pct")) roles.headline = loop;
  }
  if (t.HasColumn(reference + "_status")) roles.reference = reference;
  return roles;
}

struct RowClass {
  bool penalty_ok;       // headline and reference loops both status ok
  bool converged;        // ... and both converged
  bool simulated;        // the scenario ran (not status error)
  bool headline_failed;  // simulated and the headline loop did not converge
  bool reference_failed; // the same for the reference loop: separates model error from allocation limits
};

// Simulated and the loop's status is not ok or it did not converge.
bool LoopFailed(const Table& t, std::size_t r, const std::string& loop) {
  return t.Get(r, "status") != "error" && t.HasColumn(loop + "_status") &&
         (t.Get(r, loop + "_status") != "ok" || t.Get(r, loop + "_converged") != "1");
}

RowClass Classify(const Table& t, std::size_t r, const Roles& roles) {
  const bool has = !roles.headline.empty() && !roles.reference.empty();
  RowClass c{};
  c.simulated = t.Get(r, "status") != "error";
  c.penalty_ok = has && t.Get(r, roles.headline + "_status") == "ok" && t.Get(r, roles.reference + "_status") == "ok";
  c.converged = c.penalty_ok && t.Get(r, roles.headline + "_converged") == "1" && t.Get(r, roles.reference + "_converged") == "1";
  c.headline_failed = !roles.headline.empty() && LoopFailed(t, r, roles.headline);
  c.reference_failed = !roles.reference.empty() && LoopFailed(t, r, roles.reference);
  return c;
}

std::vector<double> Values(const Table& t, const std::vector<std::size_t>& rows, const std::string& column) {
  std::vector<double> v;
  for (std::size_t r : rows) {
    const double x = std::strtod(t.Get(r, column).c_str(), nullptr);
    if (!t.Get(r, column).empty() && std::isfinite(x)) v.push_back(x);
  }
  return v;
}

void WritePenalties(JsonWriter& j, const Table& t, const std::vector<std::size_t>& rows) {
  for (const auto& p : kPenalties) WriteDistribution(j, p, Describe(Values(t, rows, p)));
}

// One loop's penalties (columns <prefix>penalty_*_pct or <loop>_penalty_vs_ideal_*): the
// distributions over the runs where each was computed (both loops ok, a non-zero reference effort).
void WriteLoopPenalties(JsonWriter& j, const Table& t, const std::vector<std::size_t>& rows, const std::string& key,
                        const std::string& first_column, const std::string& prefix, const std::string& against) {
  if (!t.HasColumn(first_column)) return;
  j.BeginObject(key).String("against", against);
  j.Integer("included", static_cast<long long>(Values(t, rows, first_column).size()));
  for (const auto& p : kPenalties) {
    WriteDistribution(j, p.substr(std::strlen("penalty_")), Describe(Values(t, rows, prefix + p.substr(std::strlen("penalty_")))));
  }
  j.EndObject();
}

// Per loop of runs.csv, over the simulated runs among `rows` (every row, or one group's): how often it
// failed to converge, the distribution of its settle time and time in tolerance, and its penalties
// against penalty.reference and the ideal loop, whatever the loops are called.
void WriteLoopStatistics(JsonWriter& j, const Table& t, const Roles& roles, const std::vector<std::size_t>& rows) {
  std::vector<std::size_t> simulated;
  for (std::size_t r : rows) {
    if (t.Get(r, "status") != "error") simulated.push_back(r);
  }
  const double n = static_cast<double>(simulated.size());
  j.BeginObject("loops");
  j.String("criterion", "over the runs that were simulated (status not error); not converged: the loop's status is not "
                        "ok or it did not settle within metrics.convergence_tolerance_deg");
  for (const std::string& loop : roles.loops) {
    long long failed = 0;
    for (std::size_t r : simulated) failed += LoopFailed(t, r, loop);
    j.BeginObject(loop);
    j.Integer("simulated_runs", static_cast<long long>(simulated.size()));
    j.Integer("not_converged", failed);
    j.Number("not_converged_fraction", simulated.empty() ? NAN : static_cast<double>(failed) / n);
    if (t.HasColumn(loop + "_settle_time_s")) {
      const std::vector<double> settle = Values(t, simulated, loop + "_settle_time_s");
      j.Number("never_settled_fraction", simulated.empty() ? NAN : (n - static_cast<double>(settle.size())) / n);
      WriteDistribution(j, "settle_time_s", Describe(settle));
      WriteDistribution(j, "time_in_tolerance_fraction", Describe(Values(t, simulated, loop + "_time_in_tolerance_fraction")));
    }
    WriteLoopPenalties(j, t, simulated, "penalty_vs_reference", loop + "_penalty_roll_pct", loop + "_penalty_",
                       roles.reference.empty() ? "penalty.reference" : roles.reference);
    WriteLoopPenalties(j, t, simulated, "penalty_vs_ideal", loop + "_penalty_vs_ideal_roll_pct", loop + "_penalty_vs_ideal_",
                       "the ideal loop");
    j.EndObject();
  }
  j.EndObject();
}

// Flight-mode campaigns (runs.csv has <loop>_detumble_time_s columns): per loop, the distribution of
// the detumble time over the simulated runs that detumbled, and the fraction that never did.
void WriteDetumbleTimes(JsonWriter& j, const Table& t, const std::string& header) {
  const std::string suffix = "_detumble_time_s";
  std::vector<std::string> loops;
  for (const std::string& column : SplitCsvLine(header)) {
    if (column.size() > suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0) {
      loops.push_back(column.substr(0, column.size() - suffix.size()));
    }
  }
  if (loops.empty()) return;
  std::vector<std::size_t> simulated;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.Get(r, "status") != "error") simulated.push_back(r);
  }
  j.BeginObject("detumble_time_s");
  j.String("criterion", "end of the loop's first bdot mode, over runs that were simulated (status not error)");
  for (const std::string& loop : loops) {
    const std::vector<double> times = Values(t, simulated, loop + suffix);
    j.BeginObject(loop);
    j.Integer("simulated_runs", static_cast<long long>(simulated.size()));
    j.Number("never_detumbled_fraction",
             simulated.empty() ? NAN : static_cast<double>(simulated.size() - times.size()) / static_cast<double>(simulated.size()));
    WriteDistribution(j, "detumbled", Describe(times));
    j.EndObject();
  }
  j.EndObject();
}

}  // namespace

CampaignInfo InfoOf(const CampaignSpec& spec) {
  return {spec.config_path, spec.base_path, spec.fingerprint, spec.runs, spec.seed, spec.GroupColumns(), spec.penalty_reference};
}

void WriteCampaignOutputs(const CampaignInfo& info, const std::string& header,
                          const std::map<long long, std::string>& rows, const std::string& directory) {
  const Table t(header, rows);
  const Roles roles = RolesOf(t, header, info.penalty_reference);
  const bool has_penalties = !roles.headline.empty() && !roles.reference.empty();
  const std::string& A = roles.headline;
  const std::string& R = roles.reference;

  AtomicOutputFile csv((fs::path(directory) / "runs.csv").string());
  csv.stream() << header << '\n';
  for (const auto& [index, row] : rows) csv.stream() << row << '\n';

  std::vector<RowClass> classes;  // per row, reused by the groups below
  std::vector<std::size_t> penalty_rows, converged_rows;
  std::map<std::string, long long> status_counts, excluded;
  long long simulated = 0, dipole_failed = 0, igrf_failed = 0;  // the headline and reference loops
  for (std::size_t r = 0; r < t.size(); ++r) {
    const RowClass c = classes.emplace_back(Classify(t, r, roles));
    ++status_counts[t.Get(r, "status")];
    if (c.penalty_ok) penalty_rows.push_back(r);
    else ++excluded[t.Get(r, "status")];
    if (c.converged) converged_rows.push_back(r);
    simulated += c.simulated;
    dipole_failed += c.headline_failed;
    igrf_failed += c.reference_failed;
  }

  AtomicOutputFile json((fs::path(directory) / "summary.json").string());
  JsonWriter j(json.stream());
  j.BeginObject();
  j.BeginObject("campaign")
      .String("config", info.config_path)
      .String("base", info.base_path)
      .String("fingerprint", info.fingerprint)
      .Integer("runs", info.runs)
      .Integer("seed", static_cast<long long>(info.seed))
      .String("penalty_reference", info.penalty_reference);
  j.BeginArray("group_columns");
  for (const auto& g : info.group_columns) j.String("", g);
  j.EndArray().EndObject();
  j.Integer("rows", static_cast<long long>(t.size())).Bool("complete", static_cast<long long>(t.size()) == info.runs);
  j.BeginObject("status_counts");
  for (const auto& [status, n] : status_counts) j.Integer(status, n);
  j.EndObject();
  // The headline pair under the keys the campaigns of the paper's loops (dipole vs igrf) have always
  // had; `loops` below has every loop under its own name.
  j.BeginObject("dipole_not_converged")
      .String("criterion", A + " loop not converged: its status is not ok, or some final |commanded - actual| angle exceeds "
                               "metrics.convergence_tolerance_deg; over the runs that simulated (status ok or non_finite); "
                               "runs whose scenario threw (status error) are counted separately")
      .Integer("simulated_runs", simulated)
      .Integer("failed", dipole_failed)
      .Number("fraction", simulated > 0 ? static_cast<double>(dipole_failed) / static_cast<double>(simulated) : NAN)
      .Integer("error_runs", static_cast<long long>(t.size()) - simulated)
      .Integer("igrf_not_converged", igrf_failed)
      .String("loop", A)
      .String("reference", R)
      .EndObject();
  WriteDetumbleTimes(j, t, header);
  std::vector<std::size_t> all_rows(t.size());
  for (std::size_t r = 0; r < t.size(); ++r) all_rows[r] = r;
  WriteLoopStatistics(j, t, roles, all_rows);
  if (has_penalties) {
    j.BeginObject("penalties").String("criterion", "runs whose " + A + " and " + R + " loops both ended with status ok "
                                                   "(finite states); other runs are excluded and counted by their status");
    j.String("definition", "100 (E_" + A + " - E_" + R + ") / E_" + R + " per effort metric (applied torque impulse per axis, "
                           "roll + yaw, rod dipole effort and energy)");
    j.Integer("included", static_cast<long long>(penalty_rows.size()));
    j.BeginObject("excluded_by_status");
    for (const auto& [status, n] : excluded) j.Integer(status, n);
    j.EndObject();
    WritePenalties(j, t, penalty_rows);
    j.EndObject();
    j.BeginObject("penalties_converged")
        .String("criterion", "as penalties, and both the " + A + " and " + R + " loops converged")
        .Integer("included", static_cast<long long>(converged_rows.size()));
    WritePenalties(j, t, converged_rows);
    j.EndObject();
  }
  j.BeginObject("groups");
  for (const auto& column : info.group_columns) {
    std::vector<std::string> labels;  // in order of first appearance by run index
    std::map<std::string, std::vector<std::size_t>> members;
    for (std::size_t r = 0; r < t.size(); ++r) {
      const std::string& label = t.Get(r, column);
      if (!members.contains(label)) labels.push_back(label);
      members[label].push_back(r);
    }
    j.BeginObject(column);
    for (const auto& label : labels) {
      long long ran = 0, failed = 0, igrf = 0;
      std::vector<std::size_t> ok_rows;
      for (std::size_t r : members[label]) {
        const RowClass& c = classes[r];
        ran += c.simulated;
        failed += c.headline_failed;
        igrf += c.reference_failed;
        if (c.penalty_ok) ok_rows.push_back(r);
      }
      j.BeginObject(label)
          .Integer("runs", static_cast<long long>(members[label].size()))
          .Integer("dipole_not_converged", failed)
          .Number("dipole_not_converged_fraction", ran > 0 ? static_cast<double>(failed) / static_cast<double>(ran) : NAN)
          .Integer("igrf_not_converged", igrf)
          .Integer("penalty_included", static_cast<long long>(ok_rows.size()));
      if (has_penalties) WritePenalties(j, t, ok_rows);
      WriteLoopStatistics(j, t, roles, members[label]);  // every loop, as the top-level `loops`, over this group
      j.EndObject();
    }
    j.EndObject();
  }
  j.EndObject();
  j.String("histogram", "histogram.csv");
  j.EndObject();
  j.End();

  AtomicOutputFile hist((fs::path(directory) / "histogram.csv").string());
  hist.stream() << "penalty,bin_low_pct,bin_high_pct,count\n";
  // The headline penalties, then every compared loop's against the reference (<loop>_penalty_*).
  std::vector<std::pair<std::string, std::vector<std::size_t>>> histograms;
  if (has_penalties) {
    for (const auto& p : kPenalties) histograms.emplace_back(p, penalty_rows);
  }
  for (const std::string& loop : roles.loops) {
    if (!t.HasColumn(loop + "_penalty_roll_pct")) continue;
    for (const auto& p : kPenalties) histograms.emplace_back(loop + "_" + p, all_rows);  // empty cells: not computed
  }
  for (const auto& [p, rows_of] : histograms) {
    const Histogram h = MakeHistogram(Values(t, rows_of, p), kHistogramBins);
    if (h.counts.empty()) continue;
    const double width = (h.high - h.low) / static_cast<double>(h.counts.size());
    // The open-ended first and last bins say so in words ("-inf", "inf"), not as numbers.
    hist.stream() << CsvLine({p, "-inf", h.low, h.below});
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
      const double lo = h.low + width * static_cast<double>(b);
      const double hi = b + 1 == h.counts.size() ? h.high : h.low + width * static_cast<double>(b + 1);
      hist.stream() << CsvLine({p, lo, hi, h.counts[b]});
    }
    hist.stream() << CsvLine({p, h.high, "inf", h.above});
  }
  csv.Commit();
  hist.Commit();
  json.Commit();
}

CampaignInfo ReadCampaignInfo(const std::string& directory) {
  const std::string path = (fs::path(directory) / "summary.json").string();
  CampaignInfo info;
  try {
    // JSON is YAML; read under the rules of every input file (regular, capped, no alias bombs).
    const YAML::Node root = ParseYamlDocument(ReadInputFile(path, kMaxInputFileBytes, "summary.json"), ClipForMessage(path));
    const YAML::Node c = root["campaign"];
    info.config_path = c["config"].as<std::string>();
    info.base_path = c["base"].as<std::string>();
    info.fingerprint = c["fingerprint"].as<std::string>();
    info.runs = c["runs"].as<long long>();
    if (info.runs < 1 || info.runs > kMaxCampaignRuns) {
      throw InputError(ClipForMessage(path) + ": campaign.runs = " + std::to_string(info.runs) + ": must be within [1, " +
                       std::to_string(kMaxCampaignRuns) + "]");
    }
    info.seed = c["seed"].as<std::uint64_t>();
    if (c["penalty_reference"]) info.penalty_reference = c["penalty_reference"].as<std::string>();
    for (const auto& g : c["group_columns"]) info.group_columns.push_back(g.as<std::string>());
  } catch (const YAML::Exception& e) {
    throw InputError(ClipForMessage(path) + ": not the summary.json of a finished magsim mc campaign (" +
                     ClipForMessage(e.msg) + ")");
  }
  return info;
}

}  // namespace magsim::mc
