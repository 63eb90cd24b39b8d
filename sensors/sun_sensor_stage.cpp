#include "sun_sensor_stage.hpp"

namespace magsim {
namespace {

std::vector<Eigen::Vector3d> Normals(const std::vector<SunSensorHead>& heads) {
  std::vector<Eigen::Vector3d> n;
  if (heads.empty()) {  // the six body faces
    for (int axis = 0; axis < 3; ++axis) {
      n.push_back(Eigen::Vector3d::Unit(axis));
      n.push_back(-Eigen::Vector3d::Unit(axis));
    }
    return n;
  }
  for (const SunSensorHead& h : heads) n.emplace_back(h.normal[0], h.normal[1], h.normal[2]);
  return n;
}

}  // namespace

void SunSensorStageConfig::Validate(const schema::Checker& check) const {
  if (type != SunSensorType::kCoarse) return;
  check.Require(heads.empty() || (heads.size() >= 3 && heads.size() <= static_cast<std::size_t>(kMaxCoarseSunHeads)),
                "heads", "needs 3 to 16 heads (absent: six on ±x, ±y, ±z)");
  for (std::size_t i = 0; i < heads.size(); ++i) {
    const auto& a = heads[i].normal;
    check.Require(a[0] != 0.0 || a[1] != 0.0 || a[2] != 0.0, "heads[" + std::to_string(i) + "].normal",
                  "must not be zero");
  }
}

CoarseSunSensorConfig SunSensorStageConfig::Coarse(double period_s) const {
  CoarseSunSensorConfig c;
  c.head_normals_B = Normals(heads);
  c.fov_half_angle_rad = coarse_fov_rad;
  c.noise = noise_fraction;
  c.bias = bias_fraction;
  c.detection_threshold = detection_threshold;
  c.min_illuminated_fraction = coarse_min_illuminated_fraction;
  c.sample_period_s = period_s;
  return c;
}

FineSunSensorConfig SunSensorStageConfig::Fine(double period_s) const {
  FineSunSensorConfig c;
  c.mounting_rad = mounting_rad;
  c.fov_half_angle_rad = fine_fov_rad;
  c.noise_rad = noise_rad;
  c.bias_rad = {bias_alpha_rad, bias_beta_rad};
  c.resolution_rad = resolution_rad;
  c.min_illuminated_fraction = fine_min_illuminated_fraction;
  c.sample_period_s = period_s;
  return c;
}

SunSensorStage::SunSensorStage(const SunSensorStageConfig& config, double period_s, std::uint64_t run_seed)
    : type_(config.type),
      coarse_(config.Coarse(period_s)),
      fine_(config.Fine(period_s)),
      clock_(period_s),
      noise_(run_seed, "sun_sensor") {}

void SunSensorStage::Sample(const TruthSample& truth, Measurement& m) {
  m.sun_new = clock_.Due(truth.t_s);
  if (m.sun_new) {
    if (type_ == SunSensorType::kCoarse) {
      const CoarseSunReading r = coarse_.Read(truth.t_s, truth.sun_B, truth.illuminated_fraction, noise_);
      s_B_ = r.s_B;
      valid_ = r.valid;
    } else {
      const FineSunReading r = fine_.Read(truth.t_s, truth.sun_B, truth.illuminated_fraction, noise_);
      s_B_ = r.s_B;
      valid_ = r.valid;
    }
  }
  m.sun_B = s_B_;
  m.sun_valid = valid_;
}

}  // namespace magsim
