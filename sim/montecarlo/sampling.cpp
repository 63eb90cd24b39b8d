#include "sampling.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "core/input_error.hpp"
#include "sim/io/general_format.hpp"

namespace magsim::mc {
namespace {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// [0, 1) with 53 random bits.
double Uniform01(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

// Box–Muller (one of the pair is used, so each variate consumes exactly two engine outputs).
double StandardNormal(std::mt19937_64& engine) {
  const double u1 = 1.0 - Uniform01(engine);  // (0, 1]: log is finite
  const double u2 = Uniform01(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double DrawScalar(const Dispersion& d, std::mt19937_64& engine) {
  if (d.kind == DispersionKind::kUniform) return d.min + (d.max - d.min) * Uniform01(engine);
  constexpr int kMaxRedraws = 100000;
  for (int i = 0; i < kMaxRedraws; ++i) {
    const double v = d.mean + d.std_dev * StandardNormal(engine);
    if (v >= d.min && v <= d.max) return v;
  }
  throw InputError(d.location + ": " + ClipForMessage(d.name) + ": no draw inside the truncation window after " +
                   std::to_string(kMaxRedraws) + " tries");
}

}  // namespace

std::uint64_t RunSeed(std::uint64_t master_seed, long long run_index) {
  return SplitMix64(SplitMix64(master_seed) + static_cast<std::uint64_t>(run_index));
}

RunDraw DrawRun(const CampaignSpec& spec, long long run_index) {
  RunDraw draw;
  draw.seed = RunSeed(spec.seed, run_index);
  draw.overrides = spec.fixed_overrides;
  std::mt19937_64 engine(draw.seed);

  // Mixed-radix digits of the grid cell, last grid fastest.
  std::vector<std::size_t> grid_digit(spec.dispersions.size(), 0);
  long long cell = run_index % spec.GridCells();
  for (std::size_t i = spec.dispersions.size(); i-- > 0;) {
    const Dispersion& d = spec.dispersions[i];
    if (d.kind != DispersionKind::kGrid) continue;
    grid_digit[i] = static_cast<std::size_t>(cell % static_cast<long long>(d.values.size()));
    cell /= static_cast<long long>(d.values.size());
  }

  for (std::size_t i = 0; i < spec.dispersions.size(); ++i) {
    const Dispersion& d = spec.dispersions[i];
    std::string text;
    switch (d.kind) {
      case DispersionKind::kUniform:
      case DispersionKind::kNormal: {
        for (int k = 0; k < d.size; ++k) text += (k ? ", " : "") + FormatDouble(DrawScalar(d, engine));
        if (d.size > 1) text = "[" + text + "]";
        draw.overrides.push_back(d.key + "=" + text);
        break;
      }
      case DispersionKind::kDateUniform: {
        // Whole seconds, so the ISO-8601 text (millisecond resolution) is exactly the value simulated.
        const double span_s = d.to.seconds_since_j2000 - d.from.seconds_since_j2000;
        const double offset_s = std::floor(span_s * Uniform01(engine));
        text = FormatUtcIso8601(d.from.PlusSeconds(offset_s));
        draw.overrides.push_back(d.key + "=" + text);
        break;
      }
      case DispersionKind::kChoice:
      case DispersionKind::kGrid: {
        const std::size_t pick = d.kind == DispersionKind::kGrid
                                     ? grid_digit[i]
                                     : static_cast<std::size_t>(Uniform01(engine) * static_cast<double>(d.values.size()));
        text = d.values[pick].label;
        draw.overrides.insert(draw.overrides.end(), d.values[pick].overrides.begin(), d.values[pick].overrides.end());
        break;
      }
    }
    draw.values.push_back(text);
  }
  return draw;
}

}  // namespace magsim::mc
