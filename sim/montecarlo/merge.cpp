#include "merge.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/io/output_directory.hpp"
#include "sim/montecarlo/campaign_outputs.hpp"
#include "sim/montecarlo/run_row.hpp"

namespace magsim::mc {

namespace fs = std::filesystem;

namespace {

// The columns the result files address by name must exist before any row is read.
void CheckHeader(const std::string& csv, const std::string& header, const std::vector<std::string>& groups) {
  const std::vector<std::string> names = SplitCsvLine(header);
  std::vector<std::string> needed = {"index", "seed", "status", "message"};
  needed.insert(needed.end(), groups.begin(), groups.end());
  for (const std::string& name : needed) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError(csv + ":1: header has no column " + QuoteForMessage(name) +
                       " (not the runs.csv of this campaign)");
    }
  }
}

}  // namespace

void MergeCampaigns(const std::vector<std::string>& inputs, const std::string& output) {
  if (inputs.empty()) throw InputError("mc merge: give the shard directories to merge");
  CampaignInfo info;
  std::string header;
  std::map<long long, std::string> rows;
  for (std::size_t n = 0; n < inputs.size(); ++n) {
    const std::string& dir = inputs[n];
    const CampaignInfo shard = ReadCampaignInfo(dir);
    if (n == 0) info = shard;
    if (shard.fingerprint != info.fingerprint) {
      throw InputError(ClipForMessage(dir) + ": belongs to another campaign (fingerprint " +
                       ClipForMessage(shard.fingerprint) + " vs " + ClipForMessage(info.fingerprint) + " of " +
                       ClipForMessage(inputs[0]) + ")");
    }
    const std::string path = (fs::path(dir) / "runs.csv").string();
    const std::string csv = ClipForMessage(path);
    std::istringstream in(ReadInputFile(path, kMaxCampaignFileBytes, "runs.csv"));
    std::string line;
    std::getline(in, line);
    if (n == 0) {
      header = line;
      CheckHeader(csv, header, info.group_columns);
    }
    if (line != header) throw InputError(csv + ":1: header differs from " + ClipForMessage(inputs[0]) + "/runs.csv");
    const std::size_t columns = SplitCsvLine(header).size();
    for (long long line_no = 2; std::getline(in, line); ++line_no) {
      const std::string where = csv + ":" + std::to_string(line_no);
      SplitCsvRow(line, columns, where);
      const long long index = RowIndex(line);
      if (index < 0 || index >= info.runs) {
        throw InputError(where + ": not a run row of this campaign");
      }
      const auto [it, inserted] = rows.emplace(index, line);
      if (!inserted && it->second != line) {
        throw InputError(where + ": run " + std::to_string(index) +
                         " differs from the same run in another input");
      }
    }
  }
  if (static_cast<long long>(rows.size()) != info.runs) {
    long long first_missing = 0;
    while (rows.contains(first_missing)) ++first_missing;
    throw InputError("mc merge: the inputs hold " + std::to_string(rows.size()) + " of " + std::to_string(info.runs) +
                     " runs (first missing: run " + std::to_string(first_missing) + "); merge every shard");
  }
  // The merged files replace the output directory as a whole (sim/io/output_directory.hpp).
  StagedOutputDirectory staged(output);
  WriteCampaignOutputs(info, header, rows, staged.path());
  staged.Commit();
}

}  // namespace magsim::mc
