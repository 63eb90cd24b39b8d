// libFuzzer target for the TLE catalogue parser (orbits/tle.*): any byte string must either parse
// or throw InputError, never crash, hang or read out of bounds; a parsed near-Earth set must give
// SGP4 states or error codes, never throw from Propagate.
// Built by tests/fuzz/CMakeLists.txt (MAGSIM_FUZZ=ON) and run by scripts/fuzz.sh; the seed corpus is
// corpus/tle_fuzz/.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "orbits/sgp4.hpp"
#include "orbits/tle.hpp"
#include "core/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    for (const magsim::TwoLineElements& tle : magsim::ParseTleCatalog(text, "fuzz")) {
      try {
        const magsim::Sgp4 sgp4(tle, "fuzz");
        for (double t_min : {-1440.0, 0.0, 90.0, 1440.0}) (void)sgp4.Propagate(t_min);
      } catch (const magsim::InputError&) {
      }
    }
  } catch (const magsim::InputError&) {
  }
  return 0;
}
