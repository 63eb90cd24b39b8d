#include "acquisition_exit.hpp"

#include <cmath>

#include "control/laws/config_checks.hpp"
#include "core/constants.hpp"

namespace magsim {

void AcquisitionExitConfig::Validate() const {
  CheckRangeOpenLow(detumbled_rate_rad_s, 0.0, 0.5, "detumbled_rate_rad_s", "(0, 0.5]");
  CheckRange(detumbled_hold_s, 0.0, 1e5, "detumbled_hold_s", "[0, 1e5]");
  CheckRangeOpenLow(wheel_tolerance_fraction, 0.0, 0.5, "wheel_tolerance_fraction", "(0, 0.5]");
  CheckRange(wheel_hold_s, 0.0, 1e5, "wheel_hold_s", "[0, 1e5]");
  CheckRangeOpenLow(capture_pointing_rad, 0.0, kPi, "capture_pointing_rad", "(0, π]");
  CheckRangeOpenLow(capture_rate_rad_s, 0.0, 0.5, "capture_rate_rad_s", "(0, 0.5]");
  CheckRange(capture_hold_s, 0.0, 1e5, "capture_hold_s", "[0, 1e5]");
}

bool DetumbleCondition(const AcquisitionExitConfig& c, const Eigen::Vector3d& w_BI_B_rad_s) {
  return w_BI_B_rad_s.norm() < c.detumbled_rate_rad_s;
}

bool SpinUpCondition(const AcquisitionExitConfig& c, double wheel_momentum_Nms, double bias_momentum_Nms) {
  return std::fabs(wheel_momentum_Nms - bias_momentum_Nms) <= c.wheel_tolerance_fraction * std::fabs(bias_momentum_Nms);
}

bool CaptureCondition(const AcquisitionExitConfig& c, const Eigen::Quaterniond& q_OB,
                      const Eigen::Vector3d& w_BO_B_rad_s) {
  return AxisPointingError_rad(q_OB, Eigen::Vector3d::UnitZ()) <= c.capture_pointing_rad &&
         w_BO_B_rad_s.norm() < c.capture_rate_rad_s;
}

double AxisPointingError_rad(const Eigen::Quaterniond& q_RB, const Eigen::Vector3d& axis_B) {
  const Eigen::Vector3d a = axis_B.normalized();
  const Eigen::Vector3d a_R = q_RB * a;  // the body axis in R; the reference's own axis is a
  return std::atan2(a.cross(a_R).norm(), a.dot(a_R));
}

HoldCounter::HoldCounter(double hold_s, double sample_period_s) {
  CheckRangeOpenLow(sample_period_s, 0.0, 1e5, "sample_period_s", "(0, 1e5]");
  CheckRange(hold_s, 0.0, 1e5, "hold_s", "[0, 1e5]");
  hold_samples_ = std::llround(hold_s / sample_period_s);
}

bool HoldCounter::Update(bool condition) {
  const long long j = sample_++;
  if (!condition) {
    first_true_ = -1;
    return false;
  }
  if (first_true_ < 0) first_true_ = j;
  return j - first_true_ >= hold_samples_;
}

}  // namespace magsim
