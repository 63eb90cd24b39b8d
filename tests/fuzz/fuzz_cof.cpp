// libFuzzer target: the WMM COF reader (fieldmodels/coefficient_files.hpp), then a field evaluation.
#include "tests/fuzz/fuzz_coefficient_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  magsim_fuzz::FuzzCoefficientFile(data, size, [](std::istream& in) { return magsim::ReadCof(in, "fuzz.COF", "fuzz"); });
  return 0;
}
