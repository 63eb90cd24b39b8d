#pragma once
/// The paper's filtered PD law (Section 4.5), one independent channel per axis:
///   C(s) = P [1 + D · N s / (s + N)]
/// Because N s/(s + N) e = N (e − x) with the first-order filter state ẋ = N (e − x):
///   T_c,i = P_i [e_i + D_i N_i (e_i − x_i)]
/// Axis order x = roll, y = pitch, z = yaw; e = commanded − actual 3-2-1 angles of B relative to O.
///
/// Discrete (sampled) implementation with period Ts: the output has direct feedthrough of e[k]; the
/// filter is advanced by its exact zero-order-hold discretisation
///   x[k+1] = x[k] + (1 − exp(−N Ts)) (e[k] − x[k]),
/// which equals the continuous filter when e is held constant over each sample.
///
/// Initial filter state 0, as a Simulink transfer-function block starts. Consequence: a step command
/// (or a nonzero initial error e0) gives a derivative kick P·D·N·e0 at the first sample that decays
/// with time constant 1/N; with the paper's roll gains (P D N = 2 N·m/rad) and e0 = 5° that is
/// 0.17 N·m, about 2000 times the proportional part. Initialise filter_rad = e0 to suppress it.
#include <array>

#include <Eigen/Core>

#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

struct PdGains {
  double P{0.0};        ///< proportional gain [N·m/rad]
  double D_s{0.0};      ///< derivative time [s]
  double N_rad_s{1.0};  ///< derivative filter bandwidth [1/s]

  // Gains above 10⁶ are no attitude controller; the bound also keeps P·D·N·Δangle (the derivative
  // kick) below 10¹⁹ N·m, so no command or effort integral can overflow to inf.
  template <class V>
  void Describe(V& v) {
    using schema::Range;
    v(schema::Number("P", P).Unit(units::kNewtonMetresPerRadian).In(Range::Closed(0, 1e6)).Required().Doc("proportional gain"));
    v(schema::Number("D_s", D_s).Unit(units::kSeconds).In(Range::Closed(0, 1e6)).Required().Doc("derivative time"));
    v(schema::Number("N_rad_s", N_rad_s).Unit(units::kRadiansPerSecond).In(Range::LeftOpen(0, 1e6))
          .Doc("derivative filter bandwidth N"));
  }
};

struct PdState {
  Eigen::Vector3d filter_rad{0.0, 0.0, 0.0};  ///< filter states x_i (low-passed error), roll/pitch/yaw [rad]
};

class DiscretePdController {
 public:
  /// Throws InputError unless P ≥ 0, D ≥ 0, N > 0 (all finite) and sample_period_s > 0.
  DiscretePdController(const std::array<PdGains, 3>& gains_xyz, double sample_period_s);

  /// Control torque T_c [N·m] (per axis, in body axes for the closed loop) for error e[k] and state x[k].
  Eigen::Vector3d Output(const Eigen::Vector3d& error_rad, const PdState& state) const;

  /// Filter state x[k+1] from e[k] and x[k].
  PdState Update(const Eigen::Vector3d& error_rad, const PdState& state) const;

 private:
  Eigen::Vector3d P_Nm_rad_;            ///< P_i [N·m/rad]
  Eigen::Vector3d PDN_Nm_rad_;          ///< P_i D_i N_i [N·m/rad]
  Eigen::Vector3d filter_fraction_;     ///< 1 − exp(−N_i Ts) [-]
};

}  // namespace magsim
