#pragma once
/// Reference attitudes ("targets") for the attitude laws (quaternion_pd.hpp). A target is a frame R
/// that the body frame B should coincide with; each target returns, per control sample, the signal
///   q_IR      R-coordinates → I-coordinates (core/quaternion.hpp convention), and
///   w_RI_R    the angular velocity of R relative to I, in R axes [rad/s],
/// which is all the law needs (its rate error is w_BI_B − R_BR w_RI_R).
///
/// Three targets:
///  (a) OrbitalTarget: R fixed in the orbital frame O (z nadir, y = −orbit normal) with a constant
///      offset R_RO. The offset is given either as 3-2-1 Euler angles of R relative to O over the full
///      range (yaw ψ, roll φ in [−π, π], pitch θ in [−π/2, π/2]; R_RO = R1(φ) R2(θ) R3(ψ), exactly as
///      B relative to O in core/attitude.hpp) or as a unit quaternion q_OR. Then
///        q_IR = q_IO ⊗ q_OR,   w_RI_R = R_RO w_OI_O     (the offset does not turn in O).
///      The orbital frame (R_OI and w_OI_O) is an input computed by the caller from the orbit
///      (orbits/orbit.hpp R_OI, orbits/orbit_propagator.hpp w_OI_O).
///  (b) InertialTarget: q_IR constant, w_RI_R = 0.
///  (c) TwoVectorTarget: the body axis a_B exactly along the direction d_I, and the body axis c_B as
///      close as the first condition allows to the direction e_I. Construction (TRIAD, Shuster & Oh,
///      J. Guid. Control 4(1), 1981, Section II, used here to build a frame rather than to estimate
///      one): two right-handed orthonormal triads
///        body     t1 = â,   t2 = (â × ĉ)/|â × ĉ|,   t3 = t1 × t2      (constant, T = [t1 t2 t3])
///        inertial s1 = d̂,   s2 = (d̂ × ê)/|d̂ × ê|,   s3 = s1 × s2      (S = [s1 s2 s3])
///      and R_IR = S Tᵀ, so that R_IR a_B = d̂. Why c_B is then closest to ê: c_B and ê lie in the
///      planes t2⊥ and s2⊥, at the angles α_c = ∠(â, ĉ) and α_e = ∠(d̂, ê) from the first axis and on
///      the same side (c·t3 = −|â × ĉ| < 0, ê·s3 = −|d̂ × ê| < 0), so R_IR c_B and ê are |α_c − α_e|
///      apart: the smallest angle any rotation taking a_B to d̂ can leave.
///      Rate (analytic, from the caller's time derivatives ḋ_I, ė_I): Ṙ_IR = Ṡ Tᵀ because T is
///      constant, so R turns with the triad S. With ṡ1 = (ḋ − s1(s1·ḋ))/|d|, ṅ = ḋ × e + d × ė for
///      n = d × e, ṡ2 = (ṅ − s2(s2·ṅ))/|n|, ṡ3 = ṡ1 × s2 + s1 × ṡ2, the angular velocity's S
///      components are (ṡ2·s3, ṡ3·s1, ṡ1·s2) (ṡ_i = ω × s_i), and w_RI_R = T · (ṡ2·s3, ṡ3·s1, ṡ1·s2).
///      NadirDirections gives nadir pointing: a_B = z_B → d = −r̂ and c_B = y_B → e = −ĥ reproduce the
///      orbital frame O exactly on any orbit (test: against orbits/ R_OI and w_OI_O to round-off).
///      Sun pointing: d = the sun direction (ḋ ≈ 2e-7 rad/s, pass 0 or its value), e = e.g. nadir.
///      Degenerate geometry: when |d̂ × ê| < kTwoVectorParallelSine (d and e within 0.2″ of parallel)
///      the rotation about d is undefined; the target then uses the I axis least aligned with d as e
///      (ė = 0) and sets ReferenceAttitude::degraded. The rotation about d jumps there: a known limit.
///
/// Accuracy (tests/control/laws/attitude_targets_test.cpp): orbital and nadir targets equal q_IO,
/// w_OI_O to < 1e-14 rad; the analytic two-vector rate matches a central difference of q_IR to 1e-9
/// relative. All At() functions are pure, never throw, never allocate, and return finite values for
/// finite inputs within the stated preconditions.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/attitude.hpp"

namespace magsim {

/// The reference signal of one control sample.
struct ReferenceAttitude {
  Eigen::Quaterniond q_IR{Eigen::Quaterniond::Identity()};  ///< reference frame R → I [-]
  Eigen::Vector3d w_RI_R_rad_s{Eigen::Vector3d::Zero()};    ///< angular velocity of R relative to I, in R [rad/s]
  bool degraded{false};  ///< two-vector target only: d ∥ e, the rotation about d was chosen arbitrarily [-]
};

/// The orbital frame of one sample, as the caller computes it from the orbit.
struct OrbitalFrame {
  Eigen::Matrix3d R_OI{Eigen::Matrix3d::Identity()};       ///< I → O, orthonormal (orbits/orbit.hpp R_OI) [-]
  Eigen::Vector3d w_OI_O_rad_s{Eigen::Vector3d::Zero()};   ///< angular velocity of O relative to I, in O [rad/s]
};

// ---- (a) orbital frame with an offset ----------------------------------------------------------

enum class OffsetForm { kEuler321, kQuaternion };

struct OrbitalTargetConfig {
  OffsetForm form{OffsetForm::kEuler321};  ///< which of the two offsets below is used [-]
  double roll_rad{0.0};   ///< φ of R relative to O (3-2-1, third rotation) [rad], in [−π, π]
  double pitch_rad{0.0};  ///< θ of R relative to O (second rotation) [rad], in [−π/2, π/2]
  double yaw_rad{0.0};    ///< ψ of R relative to O (first rotation, about z_O) [rad], in [−π, π]
  /// Offset as q_OR (R → O) [-]: finite, norm within 1e-6 of 1 (normalised on construction).
  Eigen::Quaterniond q_OR{Eigen::Quaterniond::Identity()};
  /// Throws InputError "<field>: <rule>" for a value outside its range.
  void Validate() const;
};

class OrbitalTarget {
 public:
  /// Validates the configuration (InputError) and precomputes q_OR and R_RO.
  explicit OrbitalTarget(const OrbitalTargetConfig& config);
  /// Precondition: frame.R_OI orthonormal.
  ReferenceAttitude At(const OrbitalFrame& frame) const;
  const Eigen::Quaterniond& q_OR() const { return q_OR_; }

 private:
  Eigen::Quaterniond q_OR_;
  Eigen::Matrix3d R_RO_;
};

// ---- (b) inertial attitude ---------------------------------------------------------------------

struct InertialTargetConfig {
  /// q_IR (R → I) [-]: finite, norm within 1e-6 of 1 (normalised on construction).
  Eigen::Quaterniond q_IR{Eigen::Quaterniond::Identity()};
  void Validate() const;
};

class InertialTarget {
 public:
  explicit InertialTarget(const InertialTargetConfig& config);
  ReferenceAttitude At() const { return reference_; }

 private:
  ReferenceAttitude reference_;
};

// ---- (c) two-vector pointing -------------------------------------------------------------------

/// Below this |d̂ × ê| the secondary direction is treated as parallel to the primary [-].
inline constexpr double kTwoVectorParallelSine = 1e-6;

struct TwoVectorTargetConfig {
  /// a_B, the body axis put exactly on d [-]: finite, norm in [1e-6, 1e6] (normalised).
  Eigen::Vector3d primary_axis_B{Eigen::Vector3d::UnitZ()};
  /// c_B, the body axis brought closest to e [-]: finite, norm in [1e-6, 1e6] (normalised), at least
  /// 1° away from ±a_B.
  Eigen::Vector3d secondary_axis_B{Eigen::Vector3d::UnitY()};
  void Validate() const;
};

/// The two directions of one sample, in I, with their time derivatives.
struct PointingDirections {
  Eigen::Vector3d d_I{Eigen::Vector3d::UnitX()};           ///< primary direction, any nonzero length [-]
  Eigen::Vector3d d_dot_I_1_s{Eigen::Vector3d::Zero()};    ///< d/dt of d_I [unit of d_I per s]
  Eigen::Vector3d e_I{Eigen::Vector3d::UnitZ()};           ///< secondary direction, any nonzero length [-]
  Eigen::Vector3d e_dot_I_1_s{Eigen::Vector3d::Zero()};    ///< d/dt of e_I [unit of e_I per s]
};

class TwoVectorTarget {
 public:
  explicit TwoVectorTarget(const TwoVectorTargetConfig& config);
  /// Precondition: d_I ≠ 0 and e_I ≠ 0 (a zero d is replaced by x_I and flagged degraded, so no NaN).
  ReferenceAttitude At(const PointingDirections& directions) const;

 private:
  Eigen::Matrix3d T_;  ///< body triad [t1 t2 t3] as columns [-]
};

/// Nadir pointing directions from the orbit state: d = −r (ḋ = −v) and e = −(r × v) with
/// ė = −(r × a), exact for any acceleration a_I (two-body: a ∥ r and ė = 0). With a_B = z_B and
/// c_B = y_B the two-vector target is then the orbital frame O. Lengths are unnormalised (the
/// target normalises). Precondition: r × v ≠ 0.
PointingDirections NadirDirections(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& v_I_m_s,
                                   const Eigen::Vector3d& a_I_m_s2);

}  // namespace magsim
