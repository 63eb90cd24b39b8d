#pragma once
/// `magsim mc merge`: combines the output directories of shards (or any split of one campaign) into
/// the rows and summary a single uninterrupted run would have written.
#include <string>
#include <vector>

namespace magsim::mc {

/// Checks that the inputs belong to the same campaign (fingerprint), that no run appears twice with
/// different rows and that together they hold every run; then writes runs.csv, summary.json and
/// histogram.csv into `output`. Throws InputError naming the offending directory.
void MergeCampaigns(const std::vector<std::string>& inputs, const std::string& output);

}  // namespace magsim::mc
