#pragma once
/// Large-angle attitude law: quaternion-error feedback in Wie's eigen-axis form (B. Wie, "Space
/// Vehicle Dynamics and Control", 2nd ed., AIAA 2008, §7.3 "quaternion feedback"; B. Wie, H. Weiss,
/// A. Arapostathis, "Quaternion feedback regulator for spacecraft eigenaxis rotations", J. Guid.
/// Control Dyn. 12(3), 1989):
///   u = −K q_e,vec sign(q_e,4) − C ω_e  [+ ω_BI × (J ω_BI + h_w ŷ) − J (ω_e × ω_r)  if compensated]
///
/// Error definitions (magsim's convention, core/quaternion.hpp: q_AB maps B- to A-coordinates):
///   q_e := q_RB = q_IR⁻¹ ⊗ q_IB    the attitude of B relative to the reference R. Its vector part is
///                                  ê sin(Φ/2), ê the axis (same components in R and B) about which R
///                                  is turned by Φ to give B; for small angles 2 q_e,vec equals the
///                                  3-2-1 (roll, pitch, yaw) of B relative to R (R_BR = R_RBᵀ is the
///                                  "B relative to R" matrix in the sense of R_BO, core/attitude.hpp).
///   ω_r := R_BR ω_RI_R,  ω_e := ω_BI_B − ω_r = ω_BR_B   the body rate relative to R, in B.
/// q and −q are one attitude; sign(q_e,4) (+1 at q_e,4 = 0) picks the shorter of the two rotations
/// (≤ π), so the output q_RB is returned with q_e,4 ≥ 0 and the law reads u = −K q_e,vec − C ω_e.
///
/// Gains (QuaternionPdConfig): per axis (K = diag, C = diag) or inertia-scaled (K = k J, C = c J).
/// Small-angle closed loop (derivation in docs/control_laws.md): with θ = 2 q_e,vec ≈ the small
/// rotation vector and θ̇ ≈ ω_e, J θ̈ = −(K/2) θ − C θ̇; for K = k J, C = c J every axis (principal or
/// not) obeys θ̈ + c θ̇ + (k/2) θ = 0:  ω_n = √(k/2) [rad/s],  ζ = c / √(2k)  [-].
/// (Measured: tests/control/laws/quaternion_pd_test.cpp, full inertia, 1 mrad: ω_n and ζ equal to
/// 6 digits, the whole response within 1.3e-6 θ0 of the closed form.)
///
/// Lyapunov function (our derivation, the standard argument of Wie §7.3 written for both gain forms):
///   V = ½ ω_eᵀ K⁻¹ J ω_e + 2 (1 − |q_e,4|)  [-],
///   along the closed loop V̇ = −ω_eᵀ K⁻¹ C ω_e ≤ 0, which holds
///   (1) without compensation when K = k·1 (equal per-axis K) and the reference is fixed in I
///       (ω_r = 0): the gyroscopic term drops out because ω·(K⁻¹(ω × H)) = ω·(ω × H)/k = 0;
///   (2) with compensation for any reference whose w_RI_R is constant in R (inertial, circular-orbit
///       nadir and offsets), when K⁻¹J is symmetric positive definite (K = k J; or diagonal K with a
///       principal-axes J), because the compensation makes J ω̇_e = −K q_e,vec − C ω_e exactly.
///   HasLyapunovGuarantee says which applies. Both give convergence from every attitude and rate to
///   q_e,vec = 0 (LaSalle: ω_e ≡ 0 forces K q_e,vec = 0). The law is discontinuous on q_e,4 = 0,
///   where both rotations are equally long; V is continuous there.
///   (Measured: 10³ random attitudes and rates per case, 4 % of them spinning through q_e,4 = 0:
///   V never rose by more than 6e-15 V0 per RK4 step, i.e. round-off.)
///
/// Gyroscopic compensation: OFF by default. Why: (i) case (1) needs none, and inertia-scaled gains
/// without it converged from all 10³ random states of the test as well (no proof there); (ii)
/// magsim's spacecraft carry a wheel: ω × h_w ŷ is the gyroscopic stiffness a momentum-biased
/// spacecraft lives on, and cancelling it would spend rod authority fighting it; (iii) with rods
/// alone the part of the compensation along b cannot be produced anyway (magnetic_only.hpp). Turn it
/// on for maneuvers with K = k J and unequal inertias, where it makes the rotation an exact
/// eigen-axis rotation (also with a spinning wheel, whose term it cancels too).
/// The reference's angular acceleration is taken as zero (exact for the circular-orbit and inertial
/// targets; for an eccentric orbit ω̇_OI ~ 2 e n² is left uncompensated).
///
/// Evaluate() is pure, never throws, never allocates; finite for finite inputs and unit quaternions.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/laws/attitude_targets.hpp"

namespace magsim {

enum class QuaternionGainForm { kInertiaScaled, kPerAxis };

struct QuaternionPdConfig {
  QuaternionGainForm form{QuaternionGainForm::kInertiaScaled};  ///< which gains below are used [-]
  /// K = k J [1/s²], in (0, 1]. Default: ω_n = √(k/2) = 0.01 rad/s (a 630 s period).
  double k_1_s2{2e-4};
  /// C = c J [1/s], in (0, 10]. Default: ζ = c/√(2k) = 0.7.
  double c_1_s{0.014};
  /// Per axis: diagonal of K [N·m per unit q_e,vec], each in (0, 1e3]. Default: the inertia-scaled
  /// default for a 30 kg·m² axis.
  Eigen::Vector3d K_Nm{6e-3, 6e-3, 6e-3};
  /// Per axis: diagonal of C [N·m·s/rad], each in (0, 1e4].
  Eigen::Vector3d C_Nms_rad{0.42, 0.42, 0.42};
  bool gyroscopic_compensation{false};  ///< add ω × (J ω + h_w ŷ) − J (ω_e × ω_r) (see header) [-]
  void Validate() const;
};

/// What the law reads at one control sample.
struct QuaternionPdInput {
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};  ///< body attitude B → I, unit [-]
  Eigen::Vector3d w_BI_B_rad_s{Eigen::Vector3d::Zero()};    ///< body rate relative to I, in B [rad/s]
  double wheel_momentum_Nms{0.0};  ///< h_w about y_B (only the compensation uses it) [N·m·s]
  ReferenceAttitude reference;     ///< the target of this sample (attitude_targets.hpp)
};

struct QuaternionPdOutput {
  Eigen::Vector3d T_c_B_Nm{Eigen::Vector3d::Zero()};  ///< torque demand in body axes [N·m]
  Eigen::Quaterniond q_RB{Eigen::Quaterniond::Identity()};  ///< attitude error, scalar part ≥ 0 [-]
  Eigen::Vector3d w_BR_B_rad_s{Eigen::Vector3d::Zero()};    ///< rate error ω_e [rad/s]
  double error_angle_rad{0.0};  ///< Φ = 2 atan2(|q_e,vec|, q_e,4) in [0, π] [rad]
};

class QuaternionPdLaw {
 public:
  /// Validates the configuration and the inertia (finite, symmetric to 1e-12 relative, positive
  /// definite) and throws InputError otherwise; builds K and C once.
  QuaternionPdLaw(const QuaternionPdConfig& config, const Eigen::Matrix3d& inertia_kgm2);

  QuaternionPdOutput Evaluate(const QuaternionPdInput& input) const;

  /// V = ½ ω_eᵀ K⁻¹ J ω_e + 2 (1 − q_e,4) of an output (q_e,4 ≥ 0 there) [-].
  double Lyapunov(const QuaternionPdOutput& output) const;
  /// True when V̇ ≤ 0 is proven for this configuration (cases (1) and (2) of the header); case (1)
  /// additionally needs a reference fixed in I, which the caller knows.
  bool HasLyapunovGuarantee() const { return lyapunov_guaranteed_; }

  const Eigen::Matrix3d& K() const { return K_; }  ///< [N·m]
  const Eigen::Matrix3d& C() const { return C_; }  ///< [N·m·s/rad]

 private:
  Eigen::Matrix3d J_;
  Eigen::Matrix3d K_;
  Eigen::Matrix3d C_;
  Eigen::Matrix3d K_inv_J_;  ///< K⁻¹ J, for the Lyapunov function [s²]
  bool compensate_;
  bool lyapunov_guaranteed_;
};

/// Checks an inertia matrix for the laws: finite, symmetric to 1e-12 relative, positive definite.
/// Throws InputError naming `field`.
void CheckInertia(const Eigen::Matrix3d& inertia_kgm2, const char* field);

}  // namespace magsim
