#pragma once
/// Attitude knowledge as white noise on the true 3-2-1 angles (sensors/attitude_knowledge.hpp:
/// estimated angles = true + N(0, σ²) per angle, R_BI_est = R_BO(estimate)·R_OI), the stream
/// "attitude" of the run seed. The rates are the rate reading (no gyro model) and the rate relative to
/// O uses the TRUE attitude, as before estimators were stages (outputs unchanged).
#include <cstdint>

#include "core/random_stream.hpp"
#include "estimation/attitude_estimator.hpp"
#include "sensors/attitude_knowledge.hpp"

namespace magsim {

class TruthPlusNoiseEstimator final : public AttitudeEstimator {
 public:
  TruthPlusNoiseEstimator(const AttitudeKnowledgeConfig& config, std::uint64_t run_seed)
      : knowledge_(config), noise_(run_seed, "attitude") {}
  void Estimate(const TruthSample& truth, Measurement& m) override {
    const AttitudeEstimate est = knowledge_.Estimate(truth.attitude_rad, truth.R_OI, truth.R_BI, noise_);
    m.attitude_est_rad = est.angles_rad;
    m.R_BI_est = est.R_BI;
    m.w_BO_B_rad_s = m.w_BI_B_rad_s - truth.R_BO * truth.w_OI_O_rad_s;
  }

 private:
  AttitudeKnowledge knowledge_;
  RandomStream noise_;
};

}  // namespace magsim
