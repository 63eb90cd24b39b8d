#include "random_stream.hpp"

#include <cmath>

namespace magsim {

std::uint64_t StreamSeed(std::uint64_t run_seed, std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64-bit offset basis
  for (unsigned char ch : name) {
    h ^= ch;
    h *= 0x100000001b3ULL;  // FNV-1a 64-bit prime
  }
  std::uint64_t z = run_seed ^ h;  // SplitMix64 finaliser: nearby seeds give unrelated states
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

RandomStream::RandomStream(std::uint64_t run_seed, std::string_view name) : engine_(StreamSeed(run_seed, name)) {}

double RandomStream::Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double RandomStream::Gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * Uniform() - 1.0;
    v = 2.0 * Uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);  // accept points inside the unit disc, not at its centre (log 0)
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

}  // namespace magsim
