// libFuzzer target: the Monte Carlo campaign spec loader (sim/montecarlo/campaign_spec.hpp).
// Input: a campaign YAML (its `base:` may name `base.yaml`, a valid short scenario written beside
// it), optionally followed by `#--set` and one flag per line. Checked: only InputError is thrown,
// and an accepted spec has a positive run count and grid-cell count.
#include "sim/montecarlo/campaign_spec.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tests/fuzz/tiny_models.hpp"

namespace {

std::string BaseScenario(const std::string& model_path) {
  return "epoch: 2016-01-01T00:00:00Z\nduration_s: 10\nstep_s: 0.5\n"
         "orbit: {altitude_km: 500, inclination_deg: 60}\n"
         "controller:\n  roll: {P: 0.001, D_s: 2000, N_rad_s: 1}\n  pitch: {P: 0.0015, D_s: 1100, N_rad_s: 1}\n"
         "  yaw: {P: 0.0015, D_s: 1100, N_rad_s: 1}\n"
         "commands:\n  - {time_s: 0, roll_deg: 5, pitch_deg: 0, yaw_deg: -3}\n"
         "field:\n  truth: {model: " + model_path + ", kind: reference}\n"
         "loops:\n  - {name: ideal, actuation: ideal}\n"
         "  - {name: dipole, actuation: allocation, model: {model: " + model_path + ", kind: dipole}}\n"
         "  - {name: igrf, actuation: allocation, model: {model: " + model_path + ", kind: reference}}\n"
         "output: {log_interval_s: 0}\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string model_path = magsim_fuzz::WriteScratch("tiny.COF", magsim_fuzz::kWmm2015Degree2Cof);
  static const std::string base_path = magsim_fuzz::WriteScratch("base.yaml", BaseScenario(model_path));
  (void)base_path;
  const magsim_fuzz::FileAndFlags input = magsim_fuzz::WriteFileAndFlags("campaign.yaml", data, size);
  try {
    const magsim::mc::CampaignSpec spec = magsim::mc::LoadCampaignSpec(input.path, input.set_flags);
    MAGSIM_FUZZ_CHECK(spec.runs >= 1);
    MAGSIM_FUZZ_CHECK(spec.GridCells() >= 1);
  } catch (const magsim::InputError&) {
  }
  return 0;
}
