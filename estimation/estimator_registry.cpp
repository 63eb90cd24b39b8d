// The estimator registry (attitude_estimator.hpp): one line per estimator.
#include "estimation/truth_plus_noise.hpp"

namespace magsim {
namespace {

std::unique_ptr<AttitudeEstimator> MakeTruthPlusNoise(const SensorsConfig& c, std::uint64_t seed) {
  if (!(c.attitude.noise_rad > 0.0)) return nullptr;
  return std::make_unique<TruthPlusNoiseEstimator>(c.attitude, seed);
}

}  // namespace

const std::array<EstimatorEntry, 1> kEstimators{{
    {"truth_plus_noise", "the true 3-2-1 angles plus white noise (sensors.attitude.noise_deg)", &MakeTruthPlusNoise},
}};

}  // namespace magsim
