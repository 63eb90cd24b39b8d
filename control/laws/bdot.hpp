#pragma once
/// B-dot detumbling laws (docs/conventions.md "Sensors, laws and orbits"), sampled at the control
/// period T_s from consecutive magnetometer readings b_k in body axes:
///   classic     m = −k (b_k − b_{k−1}) / T_s                       k [A·m²·s/T]
///   normalized  m = −(k/|b_k|) (u_k − u_{k−1}) / T_s,  u = b/|b|    k [N·m·s]
///               (Avanzini & Giulietti, J. Guid. Control Dyn. 35(4), 2012; k* in bdot_gain.hpp)
///   bang_bang   m_i = −m_max,i · sign(b_k,i − b_{k−1,i})            (sign(0) = 0)
/// The first sample of a B-dot mode has no previous reading and commands zero. Components on axes
/// without a rod are dropped; classic and normalized are then scaled into the rod limits keeping
/// their direction (rod_limits.hpp); bang_bang sits at ±m_max,i by construction (it needs finite
/// limits on the rods present: validate that on input, an infinite limit would command ±inf).
/// Why it detumbles: for a field fixed in inertial axes ḃ = −w_BI_B × b, so classic gives
/// m = k w × b and the torque does work (m × b)·w = −k |w × b|² ≤ 0.
/// Inputs: b_B_T is the MEASURED field (what the flight software sees). Never throws; a zero reading
/// (|b| = 0) commands zero for normalized (no direction to differentiate); no NaN for finite inputs.
#include <array>

#include <Eigen/Core>

#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

#include "control/laws/rod_limits.hpp"

namespace magsim {

enum class BdotVariant { kClassic, kNormalized, kBangBang };
inline constexpr std::array<EnumName<BdotVariant>, 3> kBdotVariantNames{
    {{BdotVariant::kClassic, "classic"}, {BdotVariant::kNormalized, "normalized"}, {BdotVariant::kBangBang, "bang_bang"}}};

/// Section `bdot`: the law of the modes with `law: bdot`.
struct BdotConfig {
  BdotVariant variant{BdotVariant::kClassic};
  double gain{0.0};                    ///< classic [A·m²·s/T] | normalized [N·m·s]; k* when avanzini_giulietti
  bool gain_avanzini_giulietti{false}; ///< gain: avanzini_giulietti (normalized only): k* is resolved at setup

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(Enum("variant", variant, kBdotVariantNames)
          .Doc("classic m = −k ḃ; normalized m = −(k/|b|) u̇ (Avanzini & Giulietti 2012); bang_bang m_i = −m_max sign(ḃ_i)"));
    v.When(variant != BdotVariant::kBangBang, "bdot.variant: classic or normalized", [&] {
      v(NumberOrKeyword("gain", gain, "avanzini_giulietti", gain_avanzini_giulietti)
            .In(schema::Range::LeftOpen(0, 1e12)).Required("is required for the classic and normalized variants")
            .Rule("must be within (0, 1e12] (A·m²·s/T for classic, N·m·s for normalized), or avanzini_giulietti")
            .Doc("k: classic in A·m²·s/T, normalized in N·m·s; avanzini_giulietti = k* = 2n(1 + sin ξ_m) J_min (normalized only)"));
    });
  }
};

struct BdotParameters {
  BdotVariant variant{BdotVariant::kClassic};
  double gain{0.0};             ///< classic: k [A·m²·s/T]; normalized: k [N·m·s]; unused by bang_bang
  double sample_period_s{1.0};  ///< T_s, > 0 [s]
};

/// The law's memory: the previous reading (none at the start of a mode).
struct BdotState {
  Eigen::Vector3d previous_b_B_T{Eigen::Vector3d::Zero()};  ///< b_{k−1} in body axes [T]
  bool has_previous{false};                                 ///< false at the first sample of a mode [-]
};

struct BdotOutput {
  Eigen::Vector3d m_B_Am2;  ///< commanded dipole after dropping and limiting [A·m²]
  BdotState next;           ///< state for the next sample
};

BdotOutput BdotCommand(const BdotParameters& params, const Eigen::Vector3d& b_B_T, const BdotState& state,
                       const RodSet& rods);

}  // namespace magsim
