#pragma once
/// Sections `spin_up` and `momentum_bias`: the keys of the momentum-bias acquisition laws
/// (momentum_bias.hpp (a), (b), (c); Sidi 1997 ch. 7) as the schema reads them. The structs are the
/// pure library's configurations with a Describe(): the ranges here are the libraries' Validate()
/// ranges, so a value the loader accepts never makes the library throw. Rules across sections (the
/// two biases agree, the wheel can hold the bias, the nutation-damping gain condition) are
/// ScenarioConfig::Validate's.
#include "control/laws/momentum_bias.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

/// The bias range of momentum_bias.hpp: negative (along −y_B = +orbit normal for a nadir pointer).
inline constexpr schema::Range kBiasMomentumRange = schema::Range::Closed(-100.0, -1e-6);

struct SpinUpSection : WheelSpinUpConfig {
  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Number("bias_momentum_Nms", bias_momentum_Nms).Unit(units::kNewtonMetreSeconds).In(kBiasMomentumRange)
          .Doc("h_b, the wheel momentum the spin-up drives to; negative = along +orbit normal when B = O"));
    v(Number("gain_1_s", gain_1_s).Unit(units::kPerSecond).In(Range::LeftOpen(0, 10))
          .Doc("k_s: τ_w = clamp(k_s (h_w − h_b), ±max_torque_Nm), so h_w → h_b at rate k_s near the bias"));
    v(Number("max_torque_Nm", max_torque_Nm).Unit(units::kNewtonMetres).In(Range::LeftOpen(0, 10))
          .Doc("the spin-up's wheel-torque limit |ḣ_w| far from the bias (the body takes its reaction)"));
  }
};

struct MomentumBiasSection : MomentumBiasPointingConfig {
  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Number("bias_momentum_Nms", bias_momentum_Nms).Unit(units::kNewtonMetreSeconds).In(kBiasMomentumRange)
          .Doc("h_b the law assumes (equal to spin_up.bias_momentum_Nms when both are given)"));
    v(Number("precession_rate_1_s", precession_rate_1_s).Unit(units::kPerSecond).In(Range::Closed(0, 0.1))
          .Doc("σ: roll/yaw cross-feed T_x = −σ h e_z, T_z = +σ h e_x; the slow (orbital-rate) mode decays at ≈ σ"));
    v(Number("nutation_damping_Nms_rad", nutation_damping_Nms_rad).In(Range::Closed(0, 100))
          .Doc("d in N·m·s/rad: T_x, T_z gain −d ω on w_BO_B; nutation decays at ≈ d (I_x + I_z)/(2 I_x I_z) − σ"));
    v(Number("pitch_stiffness_Nm_rad", pitch_stiffness_Nm_rad).Unit(units::kNewtonMetresPerRadian).In(Range::LeftOpen(0, 10))
          .Doc("k_θ: the wheel's pitch torque −k_θ e_y − d_θ ω_y"));
    v(Number("pitch_damping_Nms_rad", pitch_damping_Nms_rad).In(Range::LeftOpen(0, 100))
          .Doc("d_θ in N·m·s/rad, the pitch loop's rate gain"));
  }
};

}  // namespace magsim
