#pragma once
/// Three-axis rate-integrating gyro with Farrenkopf's noise model (Farrenkopf 1978; Crassidis &
/// Junkins, "Optimal Estimation of Dynamic Systems", 2nd ed., ch. 7, the gyro model of attitude
/// estimation and its simulation equations; Markley & Crassidis 2014, ch. 4, p. 147):
///   continuous:  ω̃ = (1 + s) (ω + β + η_v),   β̇ = η_u,
///   η_v, η_u white with spectral densities σ_v² (angle random walk) and σ_u² (rate random walk).
/// Sampled every Δt (a rate-integrating gyro reports the mean rate over the interval), the discrete
/// form that reproduces the continuous model's interval means exactly, and with them its Allan
/// variance σ_A²(τ) = σ_v²/τ + σ_u² τ / 3 at every τ = mΔt (IEEE Std 952-1997, the Allan variance annex):
///   β_{k+1} = β_k + σ_u √Δt N_u,
///   ω̃_{k+1} = (1 + s) [ ω̄_{k+1} + ½ (β_{k+1} + β_k) + √(σ_v²/Δt + σ_u² Δt / 12) N_v ],
/// N_u, N_v independent N(0, 1) per axis. The σ_u² Δt/12 term is the variance of the mean of the
/// bias's Brownian bridge between β_k and β_{k+1}, which the trapezoid ½(β_k + β_{k+1}) misses.
/// ω̄_{k+1} is the TRUE mean body rate over (t_k, t_{k+1}] (the rotation angle over Δt divided by Δt;
/// at constant rate the rate itself). s is a per-axis scale-factor error. Then each axis is rounded
/// to the nearest multiple of the resolution and clipped to ±range (the rounding residual is not
/// carried to the next sample). Axes are the body axes (no misalignment modelled).
///
/// Units: the configuration uses datasheet units, converted once to SI by the functions below; SI
/// inside. Rate random walk is the bias parameter; a datasheet's bias instability B (the flat floor of
/// the Allan deviation, ≈ 0.664 B, from flicker noise that this model does not have) can be matched at
/// one averaging time τ_c only: σ_u = 0.664 B √(3/τ_c) gives the same Allan deviation at τ_c.
///
/// Sample rate: the gyro samples every sample_period_s, which may differ from the control period;
/// call Sample() once per gyro period (sensors/sample_clock.hpp decides when). A reading is new for a
/// consumer when its t_s is later than that of the last reading it used.
/// Never throws; finite inputs give finite outputs.
#include <array>
#include <limits>

#include <Eigen/Core>

#include "core/constants.hpp"
#include "core/random_stream.hpp"

namespace magsim {

/// [deg/√h] → [rad/√s]: √h = 60 √s.
inline constexpr double RadPerSqrtSFromDegPerSqrtH(double arw_deg_per_sqrt_h) { return arw_deg_per_sqrt_h * kDegToRad / 60.0; }
/// [deg/h^1.5] → [rad/s^1.5]: h^1.5 = 3600^1.5 s^1.5 = 216 000 s^1.5.
inline constexpr double RadPerS1p5FromDegPerH1p5(double rrw_deg_per_h_1p5) { return rrw_deg_per_h_1p5 * kDegToRad / 216000.0; }
/// [deg/h] → [rad/s].
inline constexpr double RadPerSFromDegPerH(double rate_deg_h) { return rate_deg_h * kDegToRad / 3600.0; }

struct GyroConfig {
  double arw_deg_per_sqrt_h{0.0};                   ///< angle random walk σ_v [deg/√h], in [0, 100]
  double rrw_deg_per_h_1p5{0.0};                    ///< rate random walk σ_u [deg/h^1.5], in [0, 1e6]
  std::array<double, 3> initial_bias_deg_h{0, 0, 0};  ///< β(0) per axis [deg/h], each in [−36 000, 36 000] (±10 °/s)
  std::array<double, 3> scale_factor{0, 0, 0};      ///< s per axis, fractional [-], each in [−0.1, 0.1]
  double resolution_deg_s{0.0};                     ///< quantisation step per axis, 0 = none [deg/s], in [0, 1]
  double range_deg_s{std::numeric_limits<double>::infinity()};  ///< saturation per axis, inf = none [deg/s], in (0, inf]
  double sample_period_s{0.1};                      ///< Δt [s], in [1e-4, 10]
  /// Throws InputError "<field>: <rule>" on the first field outside its range (NaN included).
  void Validate() const;
};

/// One gyro sample (a typed signal).
struct GyroReading {
  double t_s{0.0};                                     ///< end of the sample interval [s]
  Eigen::Vector3d w_B_rad_s{Eigen::Vector3d::Zero()};  ///< measured mean rate over the interval, body axes [rad/s]
  bool valid{false};                                   ///< false only for a default-constructed reading (no sample yet)
  bool saturated{false};                               ///< at least one axis was clipped to ±range
};

class Gyro {
 public:
  /// Precondition: config.Validate() passed.
  explicit Gyro(const GyroConfig& config);

  /// The sample at the end of one gyro period, t_s, for the true mean body rate over that period
  /// w_mean_BI_B_rad_s. Advances the bias by one period. Draws 3 deviates N_u (when σ_u > 0) and then
  /// 3 deviates N_v (when the white-noise σ > 0) from `noise`, x, y, z in that order.
  GyroReading Sample(double t_s, const Eigen::Vector3d& w_mean_BI_B_rad_s, RandomStream& noise);

  /// The true bias β_k after the last sample (the truth an estimator's bias is compared with) [rad/s].
  const Eigen::Vector3d& bias_rad_s() const { return bias_rad_s_; }
  double sample_period_s() const { return dt_s_; }
  double arw_rad_per_sqrt_s() const { return sigma_v_; }
  double rrw_rad_per_s_1p5() const { return sigma_u_; }

 private:
  double dt_s_;
  double sigma_v_;           ///< [rad/√s]
  double sigma_u_;           ///< [rad/s^1.5]
  double bias_step_sigma_;   ///< σ_u √Δt [rad/s]
  double white_sigma_;       ///< √(σ_v²/Δt + σ_u² Δt/12) [rad/s]
  Eigen::Vector3d one_plus_scale_;
  double resolution_rad_s_;
  double range_rad_s_;
  Eigen::Vector3d bias_rad_s_;
};

}  // namespace magsim
