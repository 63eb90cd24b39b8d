#pragma once
/// The campaign's result files, computed from the runs.csv rows alone so a single run, a resumed
/// run and a merge of shards write identical files:
///   runs.csv       header + rows sorted by run index
///   summary.json   campaign identity, status counts, the dipole non-convergence fraction (criterion
///                  stated in the file), the distribution of each penalty over the runs whose dipole
///                  and igrf loops both ended with status ok (excluded runs counted by status), the
///                  same over converged runs only, and a breakdown by every choice/grid label
///   histogram.csv  per penalty: 40 bins over [p1, p99] plus below/above counts
/// Each file is written atomically (AtomicOutputFile).
#include <map>
#include <string>
#include <vector>

#include "sim/montecarlo/campaign_spec.hpp"

namespace magsim::mc {

/// What summary.json records about the campaign (and what merge checks shards agree on).
struct CampaignInfo {
  std::string config_path;
  std::string base_path;
  std::string fingerprint;
  long long runs{0};
  std::uint64_t seed{0};
  std::vector<std::string> group_columns;
  std::string penalty_reference;  ///< the base scenario's penalty.reference (empty: not recorded)
};
CampaignInfo InfoOf(const CampaignSpec& spec);

void WriteCampaignOutputs(const CampaignInfo& info, const std::string& header,
                          const std::map<long long, std::string>& rows, const std::string& directory);

/// Reads the campaign section of DIR/summary.json. Throws InputError.
CampaignInfo ReadCampaignInfo(const std::string& directory);

}  // namespace magsim::mc
