#pragma once
/// When a sensor with its own sample period samples, for a caller that steps in its own period (the
/// control or integration step). Samples are due at t_k = k · period, k = 0, 1, 2, … (counted as an
/// integer, so no drift accumulates); Due(t) is true once for each t_k, at the first call with
/// t ≥ t_k − tolerance. The tolerance (1e-9 of the period) absorbs the round-off of a caller's time
/// that is built by adding steps (0.1 + 0.1 + 0.1 ≠ 0.3). When the caller's step is longer than the
/// period, the samples that fell between two calls are skipped, one Due per call: the caller should
/// step at most one sensor period at a time.
///
/// How a consumer decides that a reading is new: every reading carries its sample time t_s; the
/// consumer remembers the t_s of the last reading it used and takes a reading as new when its t_s is
/// later (and it is valid). A reading held between samples (zero-order hold) is therefore used once.
/// Never throws; no allocation.
#include <cmath>
#include <cstdint>

namespace magsim {

class SampleClock {
 public:
  /// Precondition: period_s > 0 and finite (the sensor configs validate it).
  explicit SampleClock(double period_s) : period_s_(period_s) {}

  /// True when a sample is due at t_s; advances past every sample time ≤ t_s + tolerance.
  bool Due(double t_s) {
    const double tolerance_s = 1e-9 * period_s_;
    if (t_s + tolerance_s < static_cast<double>(next_) * period_s_) return false;
    // The next sample is the first t_k beyond t_s (so a long caller step skips, never repeats).
    next_ = static_cast<std::int64_t>(std::floor((t_s + tolerance_s) / period_s_)) + 1;
    return true;
  }

  /// The time of the next due sample [s].
  double next_sample_s() const { return static_cast<double>(next_) * period_s_; }
  double period_s() const { return period_s_; }

 private:
  double period_s_;
  std::int64_t next_{0};
};

}  // namespace magsim
