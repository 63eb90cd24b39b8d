#pragma once
/// The attitude-estimation stage of a loop: from the sensor readings (and, for the truth-based
/// estimator, the truth) to the attitude estimate the flight software flies with — the 3-2-1 angles
/// of B relative to O, R_BI and the body rate relative to O (Measurement's estimate members). The
/// estimators come from the registry (estimator_registry.cpp), one line per estimator, chosen once
/// at set-up; an estimator whose configuration asks for no error is not built, and the loop then
/// knows the true attitude (IdealAttitude below).
#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include "sensors/measurement.hpp"
#include "sensors/sensors_config.hpp"

namespace magsim {

class AttitudeEstimator {
 public:
  virtual ~AttitudeEstimator() = default;
  /// One control sample, after the sensors: writes the estimate members of `m`. Never throws.
  virtual void Estimate(const TruthSample& truth, Measurement& m) = 0;
};

/// The estimate of a loop that knows its attitude exactly: the truth, bit for bit; the rate relative
/// to O from the rate reading and the on-board orbit (w_OI_O).
inline void IdealAttitude(const TruthSample& truth, Measurement& m) {
  m.attitude_est_rad = truth.attitude_rad;
  m.R_BI_est = truth.R_BI;
  m.w_BO_B_rad_s = m.w_BI_B_rad_s - truth.R_BO * truth.w_OI_O_rad_s;
}

struct EstimatorEntry {
  std::string_view name;
  std::string_view doc;
  /// The stage, or null when the loop knows its attitude exactly. `run_seed` seeds its noise.
  std::unique_ptr<AttitudeEstimator> (*make)(const SensorsConfig& config, std::uint64_t run_seed);
};

extern const std::array<EstimatorEntry, 1> kEstimators;

}  // namespace magsim
