// libFuzzer target: the readers of `magsim mc merge` (sim/montecarlo/merge.hpp): a shard's
// summary.json (campaign identity) and runs.csv (header + rows), then the campaign statistics
// computed from those rows. Input: the summary.json text, a line `#--runs.csv`, the runs.csv text.
// Checked: only InputError is thrown (no crash on short rows, huge counts or odd numbers).
#include "sim/montecarlo/merge.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = magsim_fuzz::SplitSections(magsim_fuzz::Text(data, size), "#--runs.csv");
  const magsim_fuzz::fs::path shard = magsim_fuzz::ScratchDir() / "shard";
  magsim_fuzz::fs::create_directories(shard);
  magsim_fuzz::WriteScratch("shard/summary.json", parts[0]);
  magsim_fuzz::WriteScratch("shard/runs.csv", parts.size() > 1 ? parts[1] : "");
  try {
    magsim::mc::MergeCampaigns({shard.string()}, (magsim_fuzz::ScratchDir() / "merged").string());
  } catch (const magsim::InputError&) {
  }
  return 0;
}
