// libFuzzer target: the TLE file reader as runs use it (orbits/tle.hpp ReadTleCatalog, FindTle, and
// the SGP4 propagator with its orbit shell, orbits/orbit_propagator.hpp). Input: the file's bytes.
// Checked: only InputError is thrown; every entry found by name has that name; a state the
// propagator returns is finite and inside the 100–40 000 km shell (it throws otherwise).
#include <cmath>
#include <filesystem>
#include <string>

#include "orbits/orbit_propagator.hpp"
#include "orbits/tle.hpp"
#include "core/constants.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A new name per input, removed after reading: the reader caches a parse per (path, file stamp),
  // and the file clock ticks only every few milliseconds, so a reused name could share a stamp.
  static unsigned long counter = 0;
  const std::string name = "catalog_" + std::to_string(counter++) + ".tle";
  const std::string path = magsim_fuzz::WriteScratch(name, magsim_fuzz::Text(data, size));
  std::shared_ptr<const magsim::TleCatalog> catalog;
  try {
    catalog = magsim::ReadTleCatalog(path);
  } catch (const magsim::InputError&) {
  }
  std::filesystem::remove(path);
  if (!catalog) return 0;
  MAGSIM_FUZZ_CHECK(!catalog->entries.empty());
  for (const magsim::TwoLineElements& entry : catalog->entries) {
    try {
      MAGSIM_FUZZ_CHECK(magsim::FindTle(*catalog, entry.name, "tle_name").name == entry.name);
    } catch (const magsim::InputError&) {
      MAGSIM_FUZZ_CHECK(catalog->count_of_name.at(entry.name) > 1);  // only a repeated name is refused
    }
    try {
      auto orbit = magsim::MakeSgp4Propagator(entry, entry.epoch.PlusSeconds(600.0), "fuzz");
      for (double t_s : {0.0, 60.0, 5400.0, 86400.0}) {
        try {
          const magsim::OrbitState s = orbit->At(t_s);
          const double altitude_m = s.r_I_m.norm() - magsim::kOrbitReferenceRadius_m;
          MAGSIM_FUZZ_CHECK(s.r_I_m.allFinite() && s.v_I_m_s.allFinite());
          MAGSIM_FUZZ_CHECK(altitude_m > magsim::kMinOrbitAltitude_km * 1e3 && altitude_m < magsim::kMaxOrbitAltitude_km * 1e3);
        } catch (const magsim::InputError&) {
        }
      }
    } catch (const magsim::InputError&) {
    }
  }
  return 0;
}
