#pragma once
/// Sun sensors fixed to the body: coarse cosine heads and a fine two-axis sensor (Markley & Crassidis
/// 2014, ch. 4, sun sensors; Wertz, "Spacecraft Attitude Determination and Control", 1978, ch. 6,
/// sun sensors). Input: the
/// TRUE unit vector to the Sun in body axes s_B and the illuminated fraction ν ∈ [0, 1] of the Sun's
/// disc seen from the satellite (environment/ shadow models). Not modelled: Earth albedo and Earth
/// infrared on the heads, the apparent shift of the Sun's centre in the penumbra (≤ 0.27°, the solar
/// radius), the 1/r² change of the solar flux over the year (±3.4 %), temperature effects.
///
/// Coarse sun sensor: N heads (3 ≤ N ≤ kMaxCoarseSunHeads), head i with outward unit normal n_i
///   c_i = max(0, ν · cos θ_i · [θ_i ≤ FOV] + bias + noise_i),   cos θ_i = n_i · s_B,
/// c_i in units of the full-scale output (normal incidence, full Sun; a photodiode current cannot be
/// negative). Heads with c_i ≥ detection_threshold are used in the least-squares direction
///   ŝ = (Σ n_i n_iᵀ)⁻¹ Σ n_i c_i,   s_est = ŝ / |ŝ|,
/// which is exact for noise-free heads that see the Sun (ν cancels in the normalisation). The reading
/// is invalid with fewer than 3 used heads, with used normals that do not span space (smallest
/// eigenvalue of Σ n_i n_iᵀ below kCoarseSunMinEigenvalueRatio of the largest), or in eclipse.
///
/// Fine sun sensor: sensor frame S = B turned by the 3-2-1 mounting angles (R_SB as R_BO_Nonlinear in
/// core/attitude.hpp), boresight +z_S. It measures the two angles of the Sun's projection
///   α = atan2(s_x, s_z),  β = atan2(s_y, s_z)   (s = R_SB s_B),
/// adds bias and white noise per angle, rounds each to the nearest multiple of the resolution, and
/// reports s_B = R_SBᵀ · normalise(sin α̃ cos β̃, cos α̃ sin β̃, cos α̃ cos β̃) (= (tan α̃, tan β̃, 1)
/// normalised, without the tangents). FOV: square, |α| ≤ FOV and |β| ≤ FOV of the TRUE angles and
/// s_z > 0 (Sun in front). Invalid outside the FOV or in eclipse.
///
/// Eclipse: both sensors are invalid when ν < min_illuminated_fraction (a documented threshold of
/// each config; the fine sensor's default keeps it out of the penumbra, whose centroid shift is not
/// modelled). Sample rate: each sensor has its own sample_period_s; call Read() at the sample times
/// (sensors/sample_clock.hpp), and take a reading as new when its t_s is later than the last one used.
/// Never throws; no allocation per Read; finite inputs give finite outputs.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/constants.hpp"
#include "core/random_stream.hpp"

namespace magsim {

inline constexpr int kMaxCoarseSunHeads = 16;
/// Used head normals whose Σ n nᵀ has λ_min / λ_max below this do not determine a direction: with
/// noise ε per head the error along the weak axis grows like ε / √λ_min (≈ 30 ε here).
inline constexpr double kCoarseSunMinEigenvalueRatio = 1e-3;

struct CoarseSunSensorConfig {
  std::vector<Eigen::Vector3d> head_normals_B;   ///< outward normal of each head (normalised on construction) [-], 3 to 16 heads, non-zero
  double fov_half_angle_rad{80.0 * kDegToRad};  ///< each head's cone half-angle [rad], in (0, π/2]
  double noise{0.0};                 ///< white noise 1σ per head, fraction of full scale [-], in [0, 0.5]
  double bias{0.0};                  ///< constant offset of every head, fraction of full scale [-], in [−0.5, 0.5]
  /// Heads below this output are not used [-], in [0, 0.9]; keep it above bias + 3·noise, or unlit
  /// heads enter the least squares with their offset.
  double detection_threshold{0.05};
  double min_illuminated_fraction{0.5};  ///< ν below this: eclipse, invalid [-], in (0, 1]
  double sample_period_s{1.0};       ///< [s], in [1e-3, 100]
  /// Throws InputError "<field>: <rule>" on the first violated rule.
  void Validate() const;
};

/// One coarse sun sensor sample (a typed signal).
struct CoarseSunReading {
  double t_s{0.0};                                        ///< sample time [s]
  std::array<double, kMaxCoarseSunHeads> head_output{};   ///< c_i of heads 0 … head_count−1, full scale = 1 [-]
  int head_count{0};                                      ///< number of heads [-]
  int heads_used{0};                                      ///< heads at or above the detection threshold [-]
  Eigen::Vector3d s_B{Eigen::Vector3d::Zero()};           ///< estimated unit vector to the Sun; zero when invalid [-]
  bool valid{false};                                      ///< a direction was determined (sunlit, ≥ 3 spanning heads)
};

class CoarseSunSensor {
 public:
  /// Precondition: config.Validate() passed.
  explicit CoarseSunSensor(const CoarseSunSensorConfig& config);
  /// s_true_B: true unit vector to the Sun in B; illuminated_fraction ν ∈ [0, 1]. Draws head_count
  /// deviates (heads in order) when noise > 0, none otherwise, also in eclipse (so the stream does
  /// not depend on the geometry).
  CoarseSunReading Read(double t_s, const Eigen::Vector3d& s_true_B, double illuminated_fraction,
                        RandomStream& noise) const;

 private:
  std::array<Eigen::Vector3d, kMaxCoarseSunHeads> normals_B_;
  int head_count_;
  double cos_fov_;
  CoarseSunSensorConfig config_;
};

struct FineSunSensorConfig {
  std::array<double, 3> mounting_rad{0, 0, 0};  ///< 3-2-1 angles (x, y, z) of S relative to B [rad], each in [−π, π]
  double fov_half_angle_rad{60.0 * kDegToRad};  ///< per-axis half-angle of the square FOV [rad], in (0, 80°]
  double noise_rad{0.0};                        ///< white noise 1σ per angle [rad], in [0, 0.01]
  std::array<double, 2> bias_rad{0, 0};         ///< constant bias of α, β [rad], each in [−0.01, 0.01]
  double resolution_rad{0.0};                   ///< quantisation step of α, β, 0 = none [rad], in [0, 0.01]
  double min_illuminated_fraction{0.99};        ///< ν below this: invalid [-], in (0, 1]
  double sample_period_s{1.0};                  ///< [s], in [1e-3, 100]
  /// Throws InputError "<field>: <rule>" on the first violated rule.
  void Validate() const;
};

/// One fine sun sensor sample (a typed signal).
struct FineSunReading {
  double t_s{0.0};                               ///< sample time [s]
  double alpha_rad{0.0};                         ///< measured α (x_S–z_S plane), 0 when invalid [rad]
  double beta_rad{0.0};                          ///< measured β (y_S–z_S plane), 0 when invalid [rad]
  Eigen::Vector3d s_B{Eigen::Vector3d::Zero()};  ///< measured unit vector to the Sun; zero when invalid [-]
  bool valid{false};                             ///< the Sun is in the FOV and ν ≥ the threshold
};

class FineSunSensor {
 public:
  /// Precondition: config.Validate() passed.
  explicit FineSunSensor(const FineSunSensorConfig& config);
  /// As CoarseSunSensor::Read. Draws 2 deviates (α, β) when noise_rad > 0, also when invalid.
  FineSunReading Read(double t_s, const Eigen::Vector3d& s_true_B, double illuminated_fraction,
                      RandomStream& noise) const;

 private:
  Eigen::Matrix3d R_SB_;
  double tan_fov_;
  FineSunSensorConfig config_;
};

}  // namespace magsim
