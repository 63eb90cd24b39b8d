#pragma once
/// Per-run draws. A run's random numbers depend only on (master seed, run index): its seed is a hash
/// of the two and seeds its own std::mt19937_64, so no stream is shared between runs and results do
/// not depend on threads, shards or the resume point. Uniform and normal variates are computed here
/// from the raw 64-bit engine output (the standard fixes mt19937_64's sequence but leaves
/// std::uniform_real_distribution / std::normal_distribution to the library), so draws are the same
/// with any standard library.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/montecarlo/campaign_spec.hpp"

namespace magsim::mc {

/// SplitMix64 finaliser of (SplitMix64(master) + index): distinct, well-mixed seeds per run.
std::uint64_t RunSeed(std::uint64_t master_seed, long long run_index);

struct RunDraw {
  std::uint64_t seed{0};
  std::vector<std::string> values;     ///< per dispersion, the recorded text (value or group label)
  std::vector<std::string> overrides;  ///< fixed overrides, then every dispersion's "key=VALUE"
};

/// Grids: cell = run_index mod GridCells(), the last grid varying fastest (so runs 0 … cells−1
/// cover every combination once and any multiple of `cells` runs is balanced). The other dispersions
/// draw, in file order, from the run's engine. Throws InputError if a truncated normal finds no
/// value within its window after many redraws (cannot happen for windows LoadCampaignSpec accepts,
/// short of astronomically bad luck).
RunDraw DrawRun(const CampaignSpec& spec, long long run_index);

}  // namespace magsim::mc
