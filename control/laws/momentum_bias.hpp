#pragma once
/// Pitch-momentum-bias attitude control: a wheel on y_B held at a bias momentum h_b gives the
/// roll/yaw axes gyroscopic stiffness; the wheel controls pitch, magnetic torque controls roll/yaw
/// through the bias (Sidi, "Spacecraft Dynamics and Control", Cambridge 1997, ch. 7 "momentum-biased
/// attitude stabilization"; Wertz (ed.), "Spacecraft Attitude Determination and Control", 1978,
/// §19.3; NASA GSFC 42, Source/42fsw.c MomBiasFSW, a published baseline described in
/// docs/control_laws.md).
///
/// Sign convention. The plant is rigid_body.hpp: H_B = J ω + h_w ŷ_B, ḣ_w = −τ_w, τ_w the wheel's
/// torque on the body about y_B. For a nadir pointer B = O, and in magsim's O frame y_O = −orbit
/// normal, so the body already turns at ω_BI = (0, −n, 0). The bias is a signed wheel momentum
/// h_b < 0: along −y_B = +orbit normal, the sense of the body's own orbital momentum. Why this sign:
/// linearising Euler's equation about B = O with h_w = −h (small roll φ, yaw ψ; principal axes;
/// derivation in docs/control_laws.md) gives
///   I_x φ̈ + g ψ̇ + k_φ φ = T_x,   I_z ψ̈ − g φ̇ + k_ψ ψ = T_z,
///   g = h + n (I_y − I_x − I_z),  k_φ = n (h + n (I_y − I_z)) [+ 3n² (I_y − I_z) gravity gradient],
///   k_ψ = n (h + n (I_y − I_x)),
/// (the same holding torques as control/unloading_lever.hpp). h > 0 makes both stiffnesses positive;
/// with h < 0 (h_w > 0) they are negative, and although the undamped gyroscopic pair can still
/// oscillate, any damping destabilises it (Kelvin–Tait–Chetaev): Validate() refuses h_b ≥ 0.
///
/// Closed forms (RollYawFrequencies, NutationFrequency_rad_s): the undamped roll/yaw modes satisfy
///   I_x I_z ω⁴ − (I_x k_ψ + I_z k_φ + g²) ω² + k_φ k_ψ = 0,
/// whose roots for h ≫ n I are the nutation ω_nut ≈ |h| / √(I_x I_z) and the orbital-rate mode
/// ω_orb ≈ n (exactly n without gravity gradient: the body at rest in I). Measured against the full
/// nonlinear plant (tests/control/laws/momentum_bias_test.cpp): the free-body nutation equals
/// |h|/√(I_x I_z) to 7 digits; in orbit both roots of the quartic match to 1e-6, with and without
/// gravity gradient (at h = 0.3 N·m·s the approximations are then 5.5 % and 9 % off).
///
/// Laws (one per acquisition phase):
///  (a) spin-up: τ_w = clamp(k_s (h_w − h_b), −τ_max, τ_max): ḣ_w = −k_s (h_w − h_b) near the bias,
///      a ramp at |ḣ_w| = τ_max far from it. The body takes the reaction: total momentum is kept, so
///      the body gains −Δh_w ŷ, which a magnetic law (B-dot or the cross-product momentum dump) must
///      remove alongside.
///  (b) roll/yaw through the bias, with e = 2 q_OB,vec (q_OB,4 ≥ 0; (φ, θ, ψ) for small angles),
///      ω = ω_BO_B and h = |h_b|:
///        T_x = −d ω_x − σ h e_z,     T_z = −d ω_z + σ h e_x.
///      Why: for h ≫ I ω the slow (precession) motion obeys h (ψ̇ + n φ) = T_x, −h (φ̇ − n ψ) = T_z, so
///      the cross-fed terms give φ̇ = n ψ − σ φ, ψ̇ = −n φ − σ ψ: the orbital-rate mode decays at σ
///      [1/s]. The rate terms damp the nutation: for the fast pair I_x φ̈ + h ψ̇ = −d φ̇,
///      I_z ψ̈ − h φ̇ = −d ψ̇ it decays at d (I_x + I_z) / (2 I_x I_z). The cross-fed terms pump the
///      nutation: in I_x I_z s⁴ + h² (s + σ)² = 0 the nutation root is s ≈ ±j ω_nut + σ (first order
///      in σ/ω_nut). Hence the design rates (MomentumBiasDesignRates)
///        precession decay ≈ σ,   nutation decay ≈ d (I_x + I_z) / (2 I_x I_z) − σ,
///      and the gain condition d > 2 σ I_x I_z / (I_x + I_z) (both valid for σ, n ≪ ω_nut). Measured
///      (paper inertia, h = 1 N·m·s, σ = 1e-3, d = 0.12): the nonlinear loop decays at the exact
///      linear rates (RollYawClosedLoopMatrix) within 2e-4; the design rates are 2 % (nutation)
///      and 7 % (precession) off them.
///      The torque is a demand: the rods make it (m_x = T_z/b_y, m_z = −T_x/b_y with x/z rods, paper
///      Eq. 24's x/z part; or m = b × T / |b|², magnetic_only.hpp), and the y component of the rods'
///      torque goes to the wheel.
///  (c) pitch by the wheel: τ_w = −k_θ e_y − d_θ ω_y (returned as T_c,y).
/// Known limits: roll and yaw are coupled through the bias, so neither is controlled on its own and
/// yaw errors are corrected only at the precession rate σ (a quarter orbit of roll/yaw exchange);
/// with x/z rods only, the roll/yaw torques need b_y ≠ 0 (a polar orbit has b_y ≈ 0 over the poles
/// and on average much smaller than at low inclination); the wheel must be unloaded separately
/// (control/unloading.hpp), since the pitch loop pushes every y torque into h_w.
///
/// All Evaluate/closed-form functions are pure, never throw, never allocate; finite for finite inputs.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace magsim {

struct WheelSpinUpConfig {
  double bias_momentum_Nms{-0.5};    ///< h_b, the wheel momentum to reach [N·m·s], in [−100, −1e-6]
  double gain_1_s{0.01};             ///< k_s [1/s], in (0, 10]
  double max_torque_Nm{2e-3};        ///< τ_max, the spin-up rate limit |ḣ_w| [N·m], in (0, 10]
  void Validate() const;
};

/// (a): the wheel torque on the body τ_w [N·m] for the wheel momentum h_w [N·m·s].
double SpinUpWheelTorque_Nm(const WheelSpinUpConfig& config, double wheel_momentum_Nms);

struct MomentumBiasPointingConfig {
  double bias_momentum_Nms{-0.5};      ///< h_b [N·m·s], in [−100, −1e-6] (negative: see header)
  double precession_rate_1_s{1e-3};    ///< σ [1/s], in [0, 0.1]
  double nutation_damping_Nms_rad{0.05};  ///< d [N·m·s/rad], in [0, 100]
  double pitch_stiffness_Nm_rad{2e-3};    ///< k_θ [N·m/rad], in (0, 10]
  double pitch_damping_Nms_rad{0.1};      ///< d_θ [N·m·s/rad], in (0, 100]
  void Validate() const;
};

struct MomentumBiasInput {
  Eigen::Quaterniond q_OB{Eigen::Quaterniond::Identity()};  ///< body attitude B → O (R = O: nadir) [-]
  Eigen::Vector3d w_BO_B_rad_s{Eigen::Vector3d::Zero()};    ///< body rate relative to O, in B [rad/s]
};

struct MomentumBiasOutput {
  /// x, z: roll/yaw torque for the rods; y: the wheel's pitch torque τ_w [N·m].
  Eigen::Vector3d T_c_B_Nm{Eigen::Vector3d::Zero()};
  Eigen::Vector3d error_rad{Eigen::Vector3d::Zero()};  ///< e = 2 q_OB,vec with q_OB,4 ≥ 0 [rad]
};

/// (b) and (c). Throws nothing; call config.Validate() once on configuration.
MomentumBiasOutput MomentumBiasPointing(const MomentumBiasPointingConfig& config, const MomentumBiasInput& input);

/// ω_nut = |h| / √(I_x I_z) [rad/s] (h ≫ I ω; exact for a free body at rest but for the wheel).
/// Precondition: I_x, I_z > 0.
double NutationFrequency_rad_s(double bias_momentum_Nms, double I_x_kgm2, double I_z_kgm2);

struct RollYawModes {
  double orbital_rad_s{0.0};   ///< the slower root, ≈ n [rad/s]; 0 when not oscillatory
  double nutation_rad_s{0.0};  ///< the faster root, ≈ |h|/√(I_x I_z) [rad/s]; 0 when not oscillatory
  bool oscillatory{false};     ///< both ω² real and positive: the undamped linear model oscillates
};

/// The exact roots of the undamped quartic of the header for principal inertias (I_x, I_y, I_z)
/// [kg·m²] > 0, mean motion n ≥ 0 [rad/s] and wheel momentum h_w [N·m·s]; gravity_gradient adds
/// 3n²(I_y − I_z) to k_φ.
RollYawModes RollYawFrequencies(const Eigen::Vector3d& principal_inertia_kgm2, double mean_motion_rad_s,
                                double wheel_momentum_Nms, bool gravity_gradient);

struct MomentumBiasRates {
  double precession_decay_1_s{0.0};  ///< ≈ σ [1/s]
  double nutation_decay_1_s{0.0};    ///< ≈ d (I_x + I_z) / (2 I_x I_z) − σ [1/s]; ≤ 0: the gain condition fails
  double nutation_rad_s{0.0};        ///< ω_nut = |h_b| / √(I_x I_z) [rad/s]
};

/// The design rates of law (b) from the header's approximations, for principal inertias > 0 [kg·m²].
MomentumBiasRates MomentumBiasDesignRates(const MomentumBiasPointingConfig& config,
                                          const Eigen::Vector3d& principal_inertia_kgm2);

/// The linear roll/yaw model of the header with law (b) closed around it, state (φ, ψ, φ̇, ψ̇):
/// ẋ = A x [1/s]. Eigenvalues with negative real parts: the loop converges. With config gains of
/// zero it is the open loop.
Eigen::Matrix4d RollYawClosedLoopMatrix(const Eigen::Vector3d& principal_inertia_kgm2, double mean_motion_rad_s,
                                        double wheel_momentum_Nms, bool gravity_gradient,
                                        const MomentumBiasPointingConfig& config);

}  // namespace magsim
