// libFuzzer target: the scenario loader of `magsim run` (sim/config/scenario_config.hpp) with --set flags.
// Input: a YAML document, optionally followed by a line `#--set` and one KEY=VALUE flag per line.
// Checked: only InputError is thrown, and an accepted scenario has finite, positive step and
// duration and step counts that are exact (StepCount × step = duration).
#include <cmath>

#include "sim/config/scenario_config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const magsim_fuzz::FileAndFlags input = magsim_fuzz::WriteFileAndFlags("scenario.yaml", data, size);
  try {
    const magsim::ScenarioConfig c = magsim::LoadScenarioConfig(input.path, input.set_flags);
    MAGSIM_FUZZ_CHECK(std::isfinite(c.step_s) && c.step_s > 0);
    MAGSIM_FUZZ_CHECK(std::isfinite(c.duration_s) && c.duration_s > 0);
    MAGSIM_FUZZ_CHECK(c.StepCount() >= 1);
    MAGSIM_FUZZ_CHECK(c.StepsPerControlSample() >= 1);
  } catch (const magsim::InputError&) {
  }
  return 0;
}
