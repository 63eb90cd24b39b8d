#pragma once
/// Section `quaternion_pd`: the large-angle quaternion-feedback law (quaternion_pd.hpp) as a loop's
/// pointing law (`controller.law: quaternion_pd`, or `modes[].law: quaternion_pd`), its gains and its
/// target. Three gain forms, all the same law u = −K q_e,vec − C ω_e:
///   inertia_scaled   K = k J, C = c J: every axis ω_n = √(k/2), ζ = c/√(2k) (quaternion_pd.hpp);
///   per_axis         K = diag(K_Nm), C = diag(C_Nms_rad);
///   magnetic_only    Lovera & Astolfi's ε-scaled gains, K = ε² k_p J, C = ε k_v J (magnetic_only.hpp),
///                    meant for `allocation.method: perpendicular` on a spacecraft without a wheel.
/// Targets (attitude_targets.hpp): `orbital` = the orbital frame O turned by the active `commands`
/// entry (3-2-1 angles of R relative to O, the full range the commands accept; zero = nadir pointing);
/// `inertial` = a fixed attitude given as 3-2-1 angles of R relative to I.
#include <array>
#include <cmath>

#include "control/laws/magnetic_only.hpp"
#include "control/laws/quaternion_pd.hpp"
#include "core/constants.hpp"
#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

enum class QuaternionGains { kInertiaScaled, kPerAxis, kMagneticOnly };
inline constexpr std::array<EnumName<QuaternionGains>, 3> kQuaternionGainsNames{
    {{QuaternionGains::kInertiaScaled, "inertia_scaled"},
     {QuaternionGains::kPerAxis, "per_axis"},
     {QuaternionGains::kMagneticOnly, "magnetic_only"}}};

enum class PointingTarget { kOrbital, kInertial };
inline constexpr std::array<EnumName<PointingTarget>, 2> kPointingTargetNames{
    {{PointingTarget::kOrbital, "orbital"}, {PointingTarget::kInertial, "inertial"}}};

struct QuaternionPdSection {
  QuaternionGains gains{QuaternionGains::kInertiaScaled};
  double k_1_s2{2e-4};                                   ///< inertia_scaled: K = k J [1/s²], in (0, 1]
  double c_1_s{0.014};                                   ///< inertia_scaled: C = c J [1/s], in (0, 10]
  std::array<double, 3> K_Nm{6e-3, 6e-3, 6e-3};          ///< per_axis: diag K [N·m], each in (0, 1e3]
  std::array<double, 3> C_Nms_rad{0.42, 0.42, 0.42};     ///< per_axis: diag C [N·m·s/rad], each in (0, 1e4]
  MagneticOnlyGainsConfig magnetic;                      ///< magnetic_only: ε, k_p, k_v (magnetic_only.hpp)
  bool gyroscopic_compensation{false};                   ///< add ω × (Jω + h_w ŷ) − J(ω_e × ω_r) [-]
  PointingTarget target{PointingTarget::kOrbital};
  std::array<double, 3> inertial_attitude_rad{0, 0, 0};  ///< inertial: roll, pitch, yaw of R relative to I [rad]

  /// The pure library's configuration of these keys.
  QuaternionPdConfig Law() const {
    if (gains == QuaternionGains::kMagneticOnly) {
      QuaternionPdConfig c = magnetic.ToQuaternionPd();
      c.gyroscopic_compensation = gyroscopic_compensation;
      return c;
    }
    QuaternionPdConfig c;
    c.form = gains == QuaternionGains::kPerAxis ? QuaternionGainForm::kPerAxis : QuaternionGainForm::kInertiaScaled;
    c.k_1_s2 = k_1_s2;
    c.c_1_s = c_1_s;
    c.K_Nm = Eigen::Vector3d(K_Nm[0], K_Nm[1], K_Nm[2]);
    c.C_Nms_rad = Eigen::Vector3d(C_Nms_rad[0], C_Nms_rad[1], C_Nms_rad[2]);
    c.gyroscopic_compensation = gyroscopic_compensation;
    return c;
  }

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Enum("gains", gains, kQuaternionGainsNames)
          .Doc("inertia_scaled: K = kJ, C = cJ; per_axis: diagonal K, C; magnetic_only: K = ε²k_pJ, C = εk_vJ (Lovera & Astolfi)"));
    v.When(gains == QuaternionGains::kInertiaScaled, "quaternion_pd.gains: inertia_scaled", [&] {
      v(Number("k_1_s2", k_1_s2).In(Range::LeftOpen(0, 1)).Doc("K = k J in 1/s²; small-angle ω_n = √(k/2)"));
      v(Number("c_1_s", c_1_s).Unit(units::kPerSecond).In(Range::LeftOpen(0, 10)).Doc("C = c J; small-angle ζ = c/√(2k)"));
    });
    v.When(gains == QuaternionGains::kPerAxis, "quaternion_pd.gains: per_axis", [&] {
      v(Vector3("K_Nm", K_Nm).Unit(units::kNewtonMetres).In(Range::LeftOpen(0, 1e3)).Doc("diagonal of K (per unit q_e,vec)"));
      v(Vector3("C_Nms_rad", C_Nms_rad).In(Range::LeftOpen(0, 1e4)).Doc("diagonal of C in N·m·s/rad"));
    });
    v.When(gains == QuaternionGains::kMagneticOnly, "quaternion_pd.gains: magnetic_only", [&] {
      v(Number("epsilon", magnetic.epsilon).In(Range::LeftOpen(0, 1)).Doc("ε, the time-scale parameter"));
      v(Number("k_p_1_s2", magnetic.k_p_1_s2).In(Range::LeftOpen(0, 10)).Doc("k_p in 1/s²: K = ε² k_p J"));
      v(Number("k_v_1_s", magnetic.k_v_1_s).Unit(units::kPerSecond).In(Range::LeftOpen(0, 10)).Doc("k_v: C = ε k_v J"));
    });
    v(Bool("gyroscopic_compensation", gyroscopic_compensation)
          .Doc("add ω × (Jω + h_w ŷ) − J(ω_e × ω_r): an exact eigen-axis rotation (off: the wheel's bias stiffness is kept)"));
    v(Enum("target", target, kPointingTargetNames)
          .Doc("orbital: O turned by the active commands entry (zero = nadir); inertial: a fixed attitude in I"));
    v.When(target == PointingTarget::kInertial, "quaternion_pd.target: inertial", [&] {
      v(Vector3("inertial_attitude_deg", inertial_attitude_rad).Unit(units::kDegrees).In(Range::Closed(-180, 180))
            .Required("is required for target: inertial (roll, pitch, yaw of the target relative to I)")
            .Doc("3-2-1 roll, pitch, yaw of the target frame relative to I; pitch within ±90°"));
    });
  }
  void Validate(const schema::Checker& check) const {
    check.Require(target != PointingTarget::kInertial || std::abs(inertial_attitude_rad[1]) <= 0.5 * kPi * (1 + 1e-15),
                  "inertial_attitude_deg", "pitch (the second angle) must be within ±90°");
  }
};

}  // namespace magsim
