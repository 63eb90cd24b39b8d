// libFuzzer target: the CSV reader of `magsim field` (sim/cli/field_command.hpp) on a degree-2 WMM2015.
// The first byte picks the options (geodetic or geocentric, extrapolation allowed or not); the rest
// is the input CSV. Checked: only InputError is thrown, and every number written is finite (the
// README's rule "no nan/inf is ever written"), with 11 columns per row.
#include <cmath>
#include <sstream>

#include "sim/cli/field_command.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tests/fuzz/tiny_models.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string model_path = magsim_fuzz::WriteScratch("tiny.COF", magsim_fuzz::kWmm2015Degree2Cof);
  magsim::FieldCommandOptions options;
  options.model = model_path;
  options.coords = (data[0] & 1) ? "geocentric" : "geodetic";
  options.allow_outside_validity = (data[0] & 2) != 0;
  if (data[0] & 4) options.degree = 1;
  std::istringstream in(magsim_fuzz::Text(data + 1, size - 1));
  std::ostringstream out;
  try {
    magsim::RunFieldCommand(options, in, "fuzz.csv", out);
  } catch (const magsim::InputError&) {
    return 0;
  }
  std::istringstream written(out.str());
  std::string line;
  std::getline(written, line);  // header
  while (std::getline(written, line)) {
    int columns = 0;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      const std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      ++columns;
      if (columns > 4) {  // the computed columns (the first four echo the input)
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        MAGSIM_FUZZ_CHECK(!cell.empty() && *end == '\0');
        MAGSIM_FUZZ_CHECK(std::isfinite(v));
      }
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    MAGSIM_FUZZ_CHECK(columns == 11);
  }
  return 0;
}
