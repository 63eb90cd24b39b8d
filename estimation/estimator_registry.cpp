// The estimator registry (attitude_estimator.hpp): one line per estimator; sensors.attitude.estimator
// chooses among them.
#include "estimation/truth_plus_noise.hpp"
#include "estimation/vector_estimators.hpp"

namespace magsim {
namespace {

std::unique_ptr<AttitudeEstimator> MakeTruthPlusNoise(const EstimatorContext& c) {
  const AttitudeKnowledgeConfig& a = c.config.attitude;
  if (a.estimator != EstimatorKind::kTruthPlusNoise || !(a.noise_rad > 0.0)) return nullptr;
  return std::make_unique<TruthPlusNoiseEstimator>(a, c.run_seed);
}

std::unique_ptr<AttitudeEstimator> MakeTriad(const EstimatorContext& c) {
  if (c.config.attitude.estimator != EstimatorKind::kTriad) return nullptr;
  return std::make_unique<SnapshotEstimator>(c, SnapshotEstimator::Method::kTriad);
}

std::unique_ptr<AttitudeEstimator> MakeQuest(const EstimatorContext& c) {
  if (c.config.attitude.estimator != EstimatorKind::kQuest) return nullptr;
  return std::make_unique<SnapshotEstimator>(c, SnapshotEstimator::Method::kQuest);
}

std::unique_ptr<AttitudeEstimator> MakeMekf(const EstimatorContext& c) {
  if (c.config.attitude.estimator != EstimatorKind::kMekf) return nullptr;
  return std::make_unique<MekfEstimator>(c);
}

}  // namespace

const std::array<EstimatorEntry, 4> kEstimators{{
    {"truth_plus_noise", "the true 3-2-1 angles plus white noise (sensors.attitude.noise_deg)", &MakeTruthPlusNoise},
    {"triad", "TRIAD from the magnetometer and the sun sensor, dead reckoning on the rate reading without both",
     &MakeTriad},
    {"quest", "QUEST from the magnetometer and the sun sensor, dead reckoning on the rate reading without both",
     &MakeQuest},
    {"mekf", "multiplicative EKF with gyro bias: gyro-driven, magnetometer and sun-sensor updates", &MakeMekf},
}};

}  // namespace magsim
