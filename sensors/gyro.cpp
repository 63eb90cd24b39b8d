#include "gyro.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/range_check.hpp"

namespace magsim {

void GyroConfig::Validate() const {
  CheckRange(arw_deg_per_sqrt_h, 0.0, 100.0, "arw_deg_per_sqrt_h", "deg/sqrt(h)");
  CheckRange(rrw_deg_per_h_1p5, 0.0, 1e6, "rrw_deg_per_h_1p5", "deg/h^1.5");
  const char* const axes[3] = {"[0]", "[1]", "[2]"};
  for (int i = 0; i < 3; ++i) {
    CheckRange(initial_bias_deg_h[static_cast<std::size_t>(i)], -36000.0, 36000.0,
               std::string("initial_bias_deg_h") + axes[i], "deg/h");
    CheckRange(scale_factor[static_cast<std::size_t>(i)], -0.1, 0.1, std::string("scale_factor") + axes[i], "");
  }
  CheckRange(resolution_deg_s, 0.0, 1.0, "resolution_deg_s", "deg/s");
  CheckRange(range_deg_s, 0.0, std::numeric_limits<double>::infinity(), "range_deg_s", "deg/s", LowerBound::kOpen);
  CheckRange(sample_period_s, 1e-4, 10.0, "sample_period_s", "s");
}

Gyro::Gyro(const GyroConfig& c)
    : dt_s_(c.sample_period_s),
      sigma_v_(RadPerSqrtSFromDegPerSqrtH(c.arw_deg_per_sqrt_h)),
      sigma_u_(RadPerS1p5FromDegPerH1p5(c.rrw_deg_per_h_1p5)),
      bias_step_sigma_(sigma_u_ * std::sqrt(dt_s_)),
      white_sigma_(std::sqrt(sigma_v_ * sigma_v_ / dt_s_ + sigma_u_ * sigma_u_ * dt_s_ / 12.0)),
      one_plus_scale_(1.0 + c.scale_factor[0], 1.0 + c.scale_factor[1], 1.0 + c.scale_factor[2]),
      resolution_rad_s_(c.resolution_deg_s * kDegToRad),
      range_rad_s_(c.range_deg_s * kDegToRad),
      bias_rad_s_(RadPerSFromDegPerH(c.initial_bias_deg_h[0]), RadPerSFromDegPerH(c.initial_bias_deg_h[1]),
                  RadPerSFromDegPerH(c.initial_bias_deg_h[2])) {}

GyroReading Gyro::Sample(double t_s, const Eigen::Vector3d& w_mean_BI_B_rad_s, RandomStream& noise) {
  const Eigen::Vector3d bias_before = bias_rad_s_;
  if (bias_step_sigma_ > 0.0) {
    for (int i = 0; i < 3; ++i) bias_rad_s_[i] += bias_step_sigma_ * noise.Gaussian();
  }
  Eigen::Vector3d w = w_mean_BI_B_rad_s + 0.5 * (bias_before + bias_rad_s_);
  if (white_sigma_ > 0.0) {
    for (int i = 0; i < 3; ++i) w[i] += white_sigma_ * noise.Gaussian();
  }
  w = one_plus_scale_.cwiseProduct(w);
  GyroReading reading;
  reading.t_s = t_s;
  reading.valid = true;
  for (int i = 0; i < 3; ++i) {
    if (resolution_rad_s_ > 0.0) w[i] = std::round(w[i] / resolution_rad_s_) * resolution_rad_s_;
    if (std::abs(w[i]) > range_rad_s_) {
      w[i] = std::clamp(w[i], -range_rad_s_, range_rad_s_);
      reading.saturated = true;
    }
  }
  reading.w_B_rad_s = w;
  return reading;
}

}  // namespace magsim
