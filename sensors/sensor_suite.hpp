#pragma once
/// The sensors of one loop: the truth for every ideal sensor (the field in body axes, the body rate,
/// the wheel momentum), overwritten by each configured sensor stage from the registry
/// (sensor_stage.hpp). Noise streams are named by sensor and seeded from the run seed only, so every
/// loop with the same sensors sees the same noise (common random numbers: the loops' differences are
/// then the field source's, not the draws'). Never throws after construction.
#include <cstdint>
#include <memory>
#include <vector>

#include "sensors/measurement.hpp"
#include "sensors/sensor_stage.hpp"
#include "sensors/sensors_config.hpp"

namespace magsim {

class SensorSuite {
 public:
  /// control_period_s: the period Sample is called at [s].
  SensorSuite(const SensorsConfig& config, std::uint64_t run_seed, double control_period_s);
  /// The readings of one control sample, in place (the hot path copies no Measurement).
  void Sample(const TruthSample& truth, Measurement& m) {
    m.b_meas_B_T = truth.B_true_B_T;
    m.w_BI_B_rad_s = truth.w_BI_B_rad_s;
    m.wheel_momentum_Nms = truth.wheel_momentum_Nms;
    for (const auto& sensor : sensors_) sensor->Sample(truth, m);
  }

 private:
  std::vector<std::unique_ptr<SensorStage>> sensors_;
};

}  // namespace magsim
