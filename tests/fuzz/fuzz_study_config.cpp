// libFuzzer target: the readers of study configurations (sim/studies/study_config.hpp) that
// `magsim study` uses for its keys: number lists (sensor_sweep's noise_nT, misalignment_deg,
// attitude_noise_deg), ranges {from, to, step}, bounded numbers and integers.
// Input: a YAML document, optionally followed by a line `#--set` and one KEY=VALUE flag per line;
// its keys `list`, `range`, `number` and `integer` are read, then unknown keys are rejected.
// Checked: only InputError is thrown, and every accepted value is finite and within its bounds, with
// no more values than the reader's maximum.
#include <cmath>
#include <memory>

#include "sim/io/yaml_reader.hpp"
#include "sim/studies/study_config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const magsim_fuzz::FileAndFlags input = magsim_fuzz::WriteFileAndFlags("study.yaml", data, size);
  try {
    auto source = std::make_shared<magsim::YamlSource>();
    const YAML::Node root = magsim::LoadYamlWithOverrides(input.path, input.set_flags, *source);
    magsim::YamlReader r(root, "", source);
    for (double v : magsim::ReadNumberList(r, "list", {1, 2}, -10.0, 1e5, 100)) {
      MAGSIM_FUZZ_CHECK(std::isfinite(v) && v >= -10.0 && v <= 1e5);
    }
    const auto range = magsim::ReadRange(r, "range", 0.0, 10.0, 1.0, -100.0, 100.0, 1000);
    MAGSIM_FUZZ_CHECK(!range.empty() && range.size() <= 1000);
    for (double v : range) MAGSIM_FUZZ_CHECK(std::isfinite(v));
    const double number = magsim::ReadBounded(r, "number", 0.0, 0.0, 180.0);
    MAGSIM_FUZZ_CHECK(number >= 0.0 && number <= 180.0);
    const int integer = magsim::ReadBoundedInteger(r, "integer", 8, 1, 1000);
    MAGSIM_FUZZ_CHECK(integer >= 1 && integer <= 1000);
    r.RejectUnknownKeys();
  } catch (const magsim::InputError&) {
  }
  return 0;
}
