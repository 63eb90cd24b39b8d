#pragma once
/// Multiplicative extended Kalman filter for attitude and gyro bias (Lefferts, Markley & Shuster
/// 1982, "Kalman filtering for spacecraft attitude estimation", J. Guidance 5(5); Markley &
/// Crassidis 2014, ch. 6, the MEKF; Crassidis & Junkins, 2nd ed., ch. 7, its discrete form).
///
/// State: the reference quaternion q̂_IB (body → I; core/quaternion.hpp) and the bias β̂ [rad/s]; the
/// filter's error state x = (δθ, δβ) ∈ ℝ⁶ with q_IB = q̂_IB ⊗ exp(δθ/2) (δθ in B, core/rotation_vector.hpp)
/// and β = β̂ + δβ; covariance P (6×6) of x. Gyro model (sensors/gyro.hpp): ω̃ = ω + β + η_v,
/// β̇ = η_u, spectral densities σ_v², σ_u²; the filter does not estimate a scale factor.
///
/// Propagation over Δt with the gyro sample ω̃ of that interval, ω̂ = ω̃ − β̂ held constant:
///   q̂ ← q̂ ⊗ exp(ω̂ Δt / 2)                                 (exact for constant ω̂),
///   P ← Φ P Φᵀ + Q,  Φ = [[Φ11, Φ12], [0, I]],  with x = |ω̂| Δt, W = [ω̂×]:
///     Φ11 = I − W sin x / |ω̂| + W² (1 − cos x) / |ω̂|²,
///     Φ12 = −I Δt + W (1 − cos x) / |ω̂|² − W² (x − sin x) / |ω̂|³,
///   Q = [[(σ_v² Δt + σ_u² Δt³/3) I, −(σ_u² Δt²/2) I], [−(σ_u² Δt²/2) I, σ_u² Δt I]]
///   (the exact discrete Φ of δθ̇ = −[ω̂×] δθ − δβ − η_v for constant ω̂, and the Q of the continuous
///   noise integrated over Δt with the rotation neglected inside it; series for small x).
/// Unit-vector update (magnetometer, sun sensor): measured b̃ (normalised), reference r in I given by
/// the CALLER (the loop's own on-board field model direction, the solar ephemeris), model b = R_BI r,
/// so b ≈ b̂ + [b̂×] δθ with b̂ = R̂_BI r. Only the two components of the residual ⊥ b̂ carry
/// information (Shuster's QUEST measurement model, noise σ² (I − b bᵀ)), so the update works in the
/// plane ⊥ b̂ with an orthonormal basis E = [e1 e2]:
///   y = Eᵀ (b̃ − b̂),  H = [Eᵀ [b̂×], 0] (2×6),  R = σ² I₂,  K = P Hᵀ (H P Hᵀ + R)⁻¹,
///   Joseph form P ← (I − K H) P (I − K H)ᵀ + K R Kᵀ,  x̂ = K y,
///   reset: q̂ ← q̂ ⊗ exp(δθ̂/2), β̂ ← β̂ + δβ̂, x̂ ← 0 (the covariance is not transformed by the reset:
///   its first-order change (I − ½[δθ̂×]) is neglected, as in Markley & Crassidis).
/// This is the same update as the 3-D form with R = σ² I₃ (there b̂ has eigenvalue σ² in H P Hᵀ + R
/// and Hᵀ b̂ = 0, so the residual along b̂ gets zero gain), without the decoupled σ² direction that
/// makes the 3-D innovation matrix ill-conditioned for a small σ. Vectors at one instant are
/// processed one after the other (sequential updates), each linearised at the state reset by the
/// previous one. Magnetometer updates may add a model-error σ in quadrature (the reference is the
/// on-board model, whose direction error the loop knows): σ² = σ_sensor² + σ_model².
///
/// Positive definiteness: the Joseph form keeps P ≥ 0 for any gain; after every propagation and
/// update P is replaced by ½ (P + Pᵀ) so round-off never makes it unsymmetric. If P or the state
/// ever becomes non-finite (never seen within the documented ranges), the filter drops to
/// uninitialised and reports it; the caller re-initialises (e.g. from TRIAD).
///
/// Initialisation (documented choice): from TRIAD on two simultaneous vectors, the more accurate first
/// (estimation/triad.hpp), with TRIAD's covariance as the attitude block, the bias estimate 0 and
/// initial_bias_sigma_rad_s² I as the bias block, no attitude–bias correlation; or from any given
/// state and covariance.
///
/// Accuracy measured in tests/estimation/mekf_test.cpp: at rest with S_v = 0.1, S_u = 1e-3 the
/// converged covariance is within 1.4e-7 (relative) of Farrenkopf's closed form and the RMS error
/// within 2.4 % of it (6 seeds); over 100 Monte Carlo runs of 1 h the mean NEES is 6.05 and 97.2 % of
/// the steps lie in its 95 % χ² band; with noise-free sensors and an exact reference a 5° initial
/// error decays to ≤ 2.5e-15 rad within 3 h. Cost ≈ 0.9 µs CPU per step (propagation and two
/// updates, bench/estimation_bench.cpp). Per-step kernels never throw and never allocate; they
/// return false and change nothing for inputs outside their stated ranges.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/vector_observation.hpp"

namespace magsim {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct MekfConfig {
  /// The gyro noise the filter assumes; the ranges cover sensors/gyro.hpp's (100 °/√h, 1e6 °/h^1.5).
  double gyro_arw_rad_per_sqrt_s{1e-5};   ///< σ_v [rad/√s], in [0, 0.05]
  double gyro_rrw_rad_per_s_1p5{1e-8};    ///< σ_u [rad/s^1.5], in [0, 0.1]
  double initial_bias_sigma_rad_s{1e-3};  ///< 1σ of the initial bias estimate per axis [rad/s], in (0, 0.2]
  /// Added in quadrature to the σ of every magnetometer update: the expected direction error of the
  /// on-board field model (0 = none) [rad], in [0, π/2].
  double magnetometer_model_error_sigma_rad{0.0};
  /// Throws InputError "<field>: <rule>" on the first field outside its range.
  void Validate() const;
};

/// What the filter tells the flight software (a typed signal).
struct MekfEstimate {
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};  ///< estimated body → I [-]
  Eigen::Vector3d bias_rad_s{Eigen::Vector3d::Zero()};      ///< estimated gyro bias β̂ [rad/s]
  Eigen::Vector3d w_BI_B_rad_s{Eigen::Vector3d::Zero()};    ///< rate estimate ω̃ − β̂ of the last gyro sample [rad/s]
  Eigen::Vector3d attitude_3sigma_B_rad{Eigen::Vector3d::Zero()};  ///< 3 √P_ii of δθ about x_B, y_B, z_B [rad]
  Eigen::Vector3d bias_3sigma_rad_s{Eigen::Vector3d::Zero()};      ///< 3 √P_ii of δβ per axis [rad/s]
  bool valid{false};                                        ///< initialised (and not dropped)
};

/// The estimation error against a given truth.
struct MekfError {
  Eigen::Vector3d attitude_B_rad{Eigen::Vector3d::Zero()};  ///< δθ with q_true = q̂ ⊗ exp(δθ/2), in B [rad]
  double angle_rad{0.0};                                    ///< |δθ|, in [0, π] [rad]
  Eigen::Vector3d bias_rad_s{Eigen::Vector3d::Zero()};      ///< β_true − β̂ [rad/s]
  double nees{0.0};            ///< xᵀ P⁻¹ x of the 6-state error (χ² with 6 dof when consistent) [-]
  double nees_attitude{0.0};   ///< δθᵀ P_θθ⁻¹ δθ (χ² with 3 dof when consistent) [-]
  bool valid{false};           ///< the filter is initialised and P is positive definite
};

class Mekf {
 public:
  /// Precondition: config.Validate() passed. The filter starts uninitialised.
  explicit Mekf(const MekfConfig& config);

  /// Initialises from TRIAD on two simultaneous observations, the more accurate first (see above);
  /// false (nothing changed) when TRIAD reports them degenerate.
  bool InitialiseFromTriad(const VectorObservation& first, const VectorObservation& second);
  /// Initialises to a given state; P is symmetrised. Precondition: P symmetric positive definite.
  void Initialise(const Eigen::Quaterniond& q_IB, const Eigen::Vector3d& bias_rad_s, const Matrix6d& P);

  /// Propagates by dt_s with the gyro's mean rate of that interval (body axes). False, and nothing
  /// done, when uninitialised, dt_s ∉ (0, 100] s or the rate is not finite.
  bool Propagate(const Eigen::Vector3d& w_meas_B_rad_s, double dt_s);
  /// One unit-vector update with the observation's own σ. False, and nothing done, when
  /// uninitialised or the observation is invalid (zero or non-finite vector, σ ∉ (0, π/2]).
  bool UpdateVector(const VectorObservation& observation);
  /// UpdateVector with σ = √(σ_obs² + magnetometer_model_error_sigma_rad²).
  bool UpdateMagnetometer(const VectorObservation& observation);

  MekfEstimate Estimate() const;
  /// The error of the current estimate against the truth (q_IB_true, the true bias).
  MekfError ErrorAgainst(const Eigen::Quaterniond& q_IB_true, const Eigen::Vector3d& bias_true_rad_s) const;

  bool initialised() const { return initialised_; }
  const Eigen::Quaterniond& q_IB() const { return q_IB_; }
  const Eigen::Vector3d& bias_rad_s() const { return bias_rad_s_; }
  const Matrix6d& covariance() const { return P_; }

 private:
  /// Symmetrises P and drops the filter when anything is non-finite.
  void Condition();

  MekfConfig config_;
  Eigen::Quaterniond q_IB_{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d bias_rad_s_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d w_est_B_rad_s_{Eigen::Vector3d::Zero()};  ///< ω̃ − β̂ of the last propagation [rad/s]
  Eigen::Vector3d w_meas_B_rad_s_{Eigen::Vector3d::Zero()}; ///< ω̃ of the last propagation [rad/s]
  Matrix6d P_{Matrix6d::Zero()};
  bool initialised_{false};
};

}  // namespace magsim
