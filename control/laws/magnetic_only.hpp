#pragma once
/// Three-axis attitude control with magnetic torquers only (no wheel), as a projection of a PD torque
/// demand onto what the rods can make.
///
/// Projection. A dipole m makes the torque m × b, always perpendicular to the field b. The dipole
///   m = b × T_c / |b|²                                                       [A·m²]
/// makes m × b = (b × T_c) × b / |b|² = T_c − b̂ (b̂·T_c) = T_⊥ (ProjectPerpendicular): the part of the
/// demand perpendicular to b exactly, nothing along b (the part of T_c along b is lost), and the
/// smallest |m| that does so (m ⊥ b). Used for three rods and as the allocation's "perpendicular
/// component only" mode. |b| = 0 gives m = 0 and T_⊥ = 0 (no torque can be made).
///
/// Law and gain conditions: M. Lovera, A. Astolfi, "Spacecraft attitude control using magnetic
/// actuators", Automatica 40(8), 1405–1414, 2004 (inertial pointing; the Earth-pointing extension with
/// gravity gradient: Lovera & Astolfi, IEEE Trans. Aerosp. Electron. Syst. 42(3), 2006). They feed
/// the projected ε-scaled PD demand, here in magsim's quaternion form (quaternion_pd.hpp),
///   T_c = −ε² k_p J q_e,vec − ε k_v J ω_e,     m = b × T_c / |b|²,
/// so the closed loop is J ω̇ = −Γ(t) (ε² k_p J q_e,vec + ε k_v J ω_e) with Γ(t) = 1 − b̂ b̂ᵀ, periodic
/// with the orbit for inertial pointing. Their condition: the orbit average
///   Γ_av = (1/T) ∫ Γ(t) dt   must be positive definite,
/// and then there is an ε* > 0 such that every ε in (0, ε*) gives local exponential stability (ε* is
/// not given in closed form). Γ_av is singular exactly when b keeps one direction in the reference
/// frame all orbit (inertial pointing on an equatorial orbit in an aligned dipole field: b ∥ z_I).
/// What ε* means in practice comes from averaging: the averaged loop θ̈ = −J⁻¹Γ_av J (ε²k_p θ/2 +
/// ε k_v θ̇) (θ = 2 q_e,vec) has, per eigenvalue γ of Γ_av, the modes
///   ω_n = ε √(k_p γ / 2),   ζ = k_v √(γ / (2 k_p))          (ζ does not depend on ε),
/// and averaging is valid while these are slow against the field's variation (rate ~2n for a dipole
/// field). AnalyseMagneticOnlyGains evaluates Γ_av's eigenvalues, ω_n, ζ and the ratio max ω_n / n.
/// Measured in tests/control/laws/magnetic_only_test.cpp (3U CubeSat inertially pointing, aligned
/// dipole, 500 km, i = 60°, default gains, ratio 0.084): the orbit means of the simulated response
/// follow the averaged loop within 0.35 % of the initial error over four time constants (0.63 % at
/// ratio 0.34), and the orbit-mean offset under a constant disturbance is within 2.6 % of the
/// averaged prediction 2 K⁻¹ Γ_av⁻¹ T_d.
///
/// Known limit: pointing only on average. At every instant the component of the demand along b is
/// lost, so a disturbance is balanced only by the orbit average Γ_av T_c: the attitude settles to a
/// mean offset 2 K⁻¹ Γ_av⁻¹ T_d with an oscillation at the field's harmonics, never to a constant
/// (measured: a swing of 0.7 % of the offset with the default gains).
/// For nadir pointing the orbital-rate couplings (gyroscopic n, gravity gradient 3n²) are of the same
/// order as the ε-slow loop: the condition above is then indicative, not a proof.
///
/// All functions are pure, never throw, never allocate; finite for finite inputs.
#include <span>

#include <Eigen/Core>

#include "control/laws/quaternion_pd.hpp"

namespace magsim {

/// T − b̂ (b̂·T), the part of T perpendicular to b [unit of T]; 0 when |b| = 0.
Eigen::Vector3d ProjectPerpendicular(const Eigen::Vector3d& T_B_Nm, const Eigen::Vector3d& b_B_T);

/// m = b × T_c / |b|² [A·m²] for T_c [N·m] and b [T]; 0 when |b| = 0.
Eigen::Vector3d MagneticOnlyDipole_B_Am2(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& b_B_T);

struct MagneticOnlyGainsConfig {
  /// Defaults: ω_n = ε √(k_p γ/2) ≈ 8e-5 rad/s at γ = 0.67, 7 % of a 500 km orbit's n; ζ ≈ 0.8.
  double epsilon{0.1};     ///< ε, the time-scale parameter [-], in (0, 1]
  double k_p_1_s2{2e-6};   ///< k_p: K = ε² k_p J [1/s²], in (0, 10]
  double k_v_1_s{2e-3};    ///< k_v: C = ε k_v J [1/s], in (0, 10]
  void Validate() const;
  /// The same law as QuaternionPdConfig: inertia-scaled, k = ε² k_p, c = ε k_v, no compensation.
  QuaternionPdConfig ToQuaternionPd() const;
};

/// Γ_av = mean of (1 − b̂ b̂ᵀ) over field samples taken evenly over one orbit, in the axes of the
/// reference frame; samples with |b| = 0 are skipped (all zero: returns 0). [-]
Eigen::Matrix3d AveragedFieldProjection(std::span<const Eigen::Vector3d> b_samples_T);

struct MagneticOnlyAveragedAnalysis {
  Eigen::Vector3d gamma{Eigen::Vector3d::Zero()};  ///< eigenvalues of Γ_av, ascending, each in [0, 1] [-]
  Eigen::Vector3d natural_frequency_rad_s{Eigen::Vector3d::Zero()};  ///< averaged ω_n per eigenvalue [rad/s]
  Eigen::Vector3d damping_ratio{Eigen::Vector3d::Zero()};            ///< averaged ζ per eigenvalue [-]
  Eigen::Vector3d decay_rate_1_s{Eigen::Vector3d::Zero()};  ///< envelope decay rate Re(−s) per eigenvalue [1/s]
  double bandwidth_to_orbit_rate{0.0};  ///< max ω_n / n [-]
  bool gamma_positive_definite{false};  ///< λ_min(Γ_av) > 1e-9: Lovera & Astolfi's condition [-]
};

/// The averaged closed loop of the header for the gains, Γ_av and the mean motion n (> 0) [rad/s].
MagneticOnlyAveragedAnalysis AnalyseMagneticOnlyGains(const MagneticOnlyGainsConfig& gains,
                                                      const Eigen::Matrix3d& Gamma_av, double mean_motion_rad_s);

}  // namespace magsim
