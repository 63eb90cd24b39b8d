#pragma once
/// Seeded random streams for the sensor noise (docs/architecture.md "Randomness"). A stream is named, and
/// its state depends only on (run seed, stream name), so a loop's magnetometer draws the same numbers
/// whatever other loops, sensors, threads, shards or resume points exist.
///
/// Generator: std::mt19937_64 seeded with SplitMix64(run seed ⊕ FNV-1a-64(name)) (Steele et al. 2014
/// for SplitMix64; FNV-1a from Fowler–Noll–Vo). Gaussian deviates by the Marsaglia polar method on
/// 53-bit uniforms, written here rather than std::normal_distribution, whose algorithm the C++
/// standard leaves to the library: the same seed gives the same bytes with any standard library.
/// Never throws; draws are finite.
#include <cstdint>
#include <random>
#include <string_view>

namespace magsim {

/// SplitMix64(seed ⊕ FNV-1a-64(name)): the 64-bit seed of the stream `name` of a run.
std::uint64_t StreamSeed(std::uint64_t run_seed, std::string_view name);

class RandomStream {
 public:
  RandomStream(std::uint64_t run_seed, std::string_view name);
  /// Standard normal deviate N(0, 1).
  double Gaussian();
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform();

 private:
  std::mt19937_64 engine_;
  double spare_{0.0};        ///< the polar method makes deviates in pairs; the second waits here
  bool has_spare_{false};
};

}  // namespace magsim
