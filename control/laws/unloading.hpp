#pragma once
/// Wheel-momentum unloading in pd modes, two methods (`unloading.method`; README "Flight modes").
/// Δh = h_w − h* is the wheel's momentum error [N·m·s]; k_u the gain [1/s].
///
/// cross_product (the default; docs/conventions.md "Sensors, laws and orbits"):
///   Δh_B = Δh ŷ_B,   m_u_B = + k_u (Δh_B × b_B) / |b_B|²        [A·m²], added to the allocated dipole.
/// Sign: the torque is m_u × b = k_u ((Δh × b) × b)/|b|² = −k_u (Δh − b̂ (b̂·Δh)) = −k_u Δh_⊥b, i.e.
/// minus k_u times the part of the momentum error perpendicular to the field (the only part a dipole
/// can act on): applied alone, it changes the total angular momentum by −k_u Δh_⊥b per second, so its
/// y part −k_u (1 − b̂_y²) Δh always opposes the error (the textbook cross-product law).
/// With Δh along y, Δh × b = Δh (b_z, 0, −b_x): m_u lies in the x–z plane exactly, so rods on x and
/// z suffice. Caveat (measured, README "Flight modes"): while the PD holds the attitude, the wheel
/// torque is needs(e)·b/b_y whatever dipole is added (unloading_lever.hpp), so the PD cancels m_u's
/// effect on the wheel; what remains is a pitch error θ ≈ −k_u Δh/P_pitch, through which gravity
/// gradient drives ḣ_w ≈ +3n²(I_x − I_z) k_u Δh / P_pitch: the WRONG way when I_x > I_z.
///
/// pitch_offset (this project's law, built on that analysis): no dipole; the PD's pitch reference is
/// offset by
///   Δθ = clamp(k_u Δh / L, −Δθ_max, +Δθ_max)                    [rad]
/// with L = ∂needs_y/∂θ at the commanded attitude (unloading_lever.hpp; 3n²(I_x − I_z) at nadir,
/// 3.7e-5 N·m/rad for the paper spacecraft at 500 km). Derivation: once the pitch loop has settled
/// on the offset attitude, the wheel torque changes by L Δθ (its y part needs no division by b_y), and
/// ḣ_w = −τ_w, so ḣ_w = −k_u Δh: the error decays with time constant 1/k_u until the offset reaches
/// Δθ_max, beyond which it falls at the constant rate |L| Δθ_max. The PD's pitch stiffness P makes
/// the settled offset P/(P + L) of the reference (0.976 with the paper's pitch gains), and the law
/// assumes k_u is slow against the pitch loop's slow pole (9.3e-4 rad/s for the paper's gains):
/// the offset follows h_w, which changes over orbits. The pointing error grows by at most Δθ_max
/// (plus the PD's own error): that is the price, since a magnetic torque has no component along b.
/// Roll and yaw offsets are not used: their effect on τ_w goes through b_x/b_y, b_z/b_y, whose orbit
/// averages vanish. |L| < 1e-12 N·m/rad (no lever at this command) gives Δθ = 0.
///
/// Inputs: b_B_T is the field the flight software uses, in body axes; command_rad the commanded roll,
/// pitch, yaw of B relative to O. The flight software knows the inertia and the mean motion. Never
/// throws; |b| = 0 gives a zero dipole; no heap allocation per sample.
#include <array>

#include <Eigen/Core>

#include "core/constants.hpp"
#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

enum class UnloadingMethod { kCrossProduct, kPitchOffset };
inline constexpr std::array<EnumName<UnloadingMethod>, 2> kUnloadingMethodNames{
    {{UnloadingMethod::kCrossProduct, "cross_product"}, {UnloadingMethod::kPitchOffset, "pitch_offset"}}};

struct UnloadingParameters {          // section `unloading`
  UnloadingMethod method{UnloadingMethod::kCrossProduct};  ///< `method`: cross_product | pitch_offset
  double gain_per_s{0.0};             ///< k_u, ≥ 0 [1/s]
  double target_momentum_Nms{0.0};    ///< h*, the wheel's momentum bias [N·m·s]
  double max_offset_rad{5.0 * kDegToRad};  ///< pitch_offset: Δθ_max, > 0 [rad] (unused by cross_product)

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Enum("method", method, kUnloadingMethodNames)
          .Doc("cross_product: a dumping dipole (k_u Δh ŷ × b / |b|²); pitch_offset: the PD's pitch reference is offset"));
    v(Number("gain_per_s", gain_per_s).Unit(units::kPerSecond).In(Range::Closed(0, 1)).Required().Doc("k_u"));
    v(Number("target_momentum_Nms", target_momentum_Nms).Unit(units::kNewtonMetreSeconds).In(Range::Finite())
          .Doc("h*, within ±actuators.wheel.max_momentum_Nms"));
    v.When(method == UnloadingMethod::kPitchOffset, "unloading.method: pitch_offset", [&] {
      v(Number("max_offset_deg", max_offset_rad).Unit(units::kDegrees).In(Range::LeftOpen(0, 30))
            .Doc("Δθ_max, the largest pitch offset"));
    });
  }
};

/// The cross-product dumping dipole m_u_B [A·m²].
Eigen::Vector3d UnloadingDipole_B_Am2(const UnloadingParameters& params, double wheel_momentum_Nms,
                                      const Eigen::Vector3d& b_B_T);

/// The pitch-offset law's Δθ [rad] for the lever L [N·m/rad] (PitchUnloadingLever_Nm_rad).
double PitchUnloadingOffset_rad(const UnloadingParameters& params, double lever_Nm_rad, double wheel_momentum_Nms);

struct UnloadingCommand {
  Eigen::Vector3d m_direct_B_Am2{Eigen::Vector3d::Zero()};        ///< dipole added after allocation [A·m²]
  bool has_direct_dipole{false};                                   ///< cross_product: true
  Eigen::Vector3d reference_offset_rad{Eigen::Vector3d::Zero()};  ///< added to the PD's command (roll, pitch, yaw) [rad]
  bool has_reference_offset{false};                                ///< pitch_offset: true
};

/// The unloading stage of a pd mode: one of the two laws above per control sample.
class WheelUnloading {
 public:
  /// inertia_kgm2 [kg·m²] and mean_motion_rad_s (> 0) [rad/s]: what the flight software knows.
  WheelUnloading(const UnloadingParameters& params, const Eigen::Matrix3d& inertia_kgm2, double mean_motion_rad_s);
  UnloadingCommand Sample(double wheel_momentum_Nms, const Eigen::Vector3d& b_B_T, const Eigen::Vector3d& command_rad);

 private:
  UnloadingParameters params_;
  Eigen::Matrix3d inertia_kgm2_;
  double mean_motion_rad_s_;
  Eigen::Vector3d lever_command_rad_;  ///< the command the cached lever belongs to [rad]
  double lever_Nm_rad_;                ///< L at lever_command_rad_ [N·m/rad]
};

}  // namespace magsim
