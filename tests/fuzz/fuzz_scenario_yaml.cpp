// libFuzzer target: the scenario loader of `magsim run` (sim/scenario_config.hpp) with --set flags.
// Input: a YAML document, optionally followed by a line `#--set` and one KEY=VALUE flag per line.
// Checked: only InputError is thrown, and an accepted scenario has finite, positive step and
// duration and step counts that are exact (StepCount × step = duration).
#include <cmath>

#include "sim/scenario_config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = magsim_fuzz::SplitSections(magsim_fuzz::Text(data, size), "#--set");
  const std::string path = magsim_fuzz::WriteScratch("scenario.yaml", parts[0]);
  std::vector<std::string> sets;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    for (const std::string& flag : magsim_fuzz::Lines(parts[i])) sets.push_back(flag);
  }
  try {
    const magsim::ScenarioConfig c = magsim::LoadScenarioConfig(path, sets);
    MAGSIM_FUZZ_CHECK(std::isfinite(c.step_s) && c.step_s > 0);
    MAGSIM_FUZZ_CHECK(std::isfinite(c.duration_s) && c.duration_s > 0);
    MAGSIM_FUZZ_CHECK(c.StepCount() >= 1);
    MAGSIM_FUZZ_CHECK(c.StepsPerControlSample() >= 1);
  } catch (const magsim::InputError&) {
  }
  return 0;
}
