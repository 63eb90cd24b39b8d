#pragma once
/// Actuator models of the paper's configuration (Section 4.5) and its extensions: magnetic torque rods
/// (on x_B and z_B by default, any subset of the body axes), one reaction wheel on y_B. Turns commanded
/// dipole and wheel torque into what the hardware delivers:
///   rods:  m_i = 0 on an axis without a rod; then all rods scaled down together by the worst ratio
///          |m_i| / max_i so the direction is kept (a per-axis clip would rotate the torque, which the
///          allocation did not ask for); then each rod quantized to the nearest multiple of the
///          resolution (never above its limit); then multiplied by the fraction of the step the rods
///          are on (duty cycling, see actuator_stage.hpp): the step's mean dipole;
///   wheel: τ_w clipped to ±max torque; at/over ±max momentum a τ_w that would push |h_w| further
///          (ḣ_w = −τ_w) is set to 0;
///   torque on the body: τ_B = m_B × B_true_B + τ_w ŷ_B (paper Eq. 2 plus the wheel reaction).
#include <array>
#include <limits>

#include <Eigen/Core>

#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct ActuatorLimits {                // section `actuators`
  std::array<double, 3> max_rod_dipole_Am2{kInfinity, kInfinity, kInfinity};  ///< per rod x, y, z [A·m²]
  double max_wheel_torque_Nm{kInfinity};      ///< |τ_w| limit [N·m]
  double max_wheel_momentum_Nms{kInfinity};   ///< |h_w| limit [N·m·s]
  std::array<bool, 3> rod_axes{true, false, true};  ///< which body axes carry a rod (default x, z)
  double rod_resolution_Am2{0.0};             ///< command quantization step, 0 = none [A·m²]
  double rod_duty_cycle{1.0};                 ///< fraction of each control period the rods are on, (0, 1] [-]
  bool wheel{true};                           ///< the spacecraft has the wheel on y_B [-]
  bool wheel_given{false};

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v.Group("rods", "magnetic torque rods", [&] {
      v(Axes("axes", rod_axes).Doc("the body axes that carry a rod"));
      v(NumberOrVector3("max_dipole_Am2", max_rod_dipole_Am2).Unit(units::kAmpereSquareMetres)
            .In(Range::PositiveOrUnlimited()).Doc("per-rod limit; saturation scales all rods together (direction kept)"));
      v(Number("resolution_Am2", rod_resolution_Am2).Unit(units::kAmpereSquareMetres).In(Range{0.0})
            .Doc("command quantization step per rod (0 = none); rounding never exceeds the limit"));
      v(Number("duty_cycle", rod_duty_cycle).In(Range::LeftOpen(0, 1))
            .Doc("the rods are on for this fraction at the start of each control period"));
    });
    v.Group("wheel", "the reaction wheel on y_B", [&] {
      v(Bool("present", wheel).Given(&wheel_given)
            .Doc("false: a magnetorquer-only spacecraft (needs allocation.method: perpendicular; the wheel's log "
                 "columns are nan and its summary values empty/null)"));
      v.When(wheel, "actuators.wheel.present: true", [&] {
        v(Number("max_torque_Nm", max_wheel_torque_Nm).Unit(units::kNewtonMetres).In(Range::PositiveOrUnlimited())
              .Doc("wheel motor torque limit"));
        v(Number("max_momentum_Nms", max_wheel_momentum_Nms).Unit(units::kNewtonMetreSeconds)
              .In(Range::PositiveOrUnlimited()).Doc("wheel momentum limit"));
      });
    });
  }
};

/// Throws InputError unless every limit is > 0 (infinity = unlimited), the resolution is finite and
/// ≥ 0, the duty cycle is in (0, 1] and at least one rod exists. Call once on configuration.
void CheckActuatorLimits(const ActuatorLimits& limits);

struct ActuatorOutput {
  Eigen::Vector3d m_B_Am2;      ///< delivered dipole, mean over the step; 0 on axes without a rod [A·m²]
  double tau_wheel_Nm;          ///< delivered wheel motor torque on the body about y_B [N·m]
  Eigen::Vector3d T_mag_B_Nm;   ///< magnetic torque m_B × B_true_B; the plant's external torque [N·m]
  Eigen::Vector3d tau_B_Nm;     ///< total applied body torque T_mag_B + τ_w ŷ (for logs/checks) [N·m]
  bool rod_saturated;           ///< the dipole was scaled down
  bool wheel_saturated;         ///< τ_w was clipped by the torque or the momentum limit
  double rod_on_fraction;       ///< fraction of the step the rods were on [-]
};

/// Never throws; inputs are assumed finite. rod_on_fraction in [0, 1] scales the delivered dipole.
/// step_s > 0 is the step the outputs are held over: the wheel torque is then cut so that the
/// momentum ends the step within ±max_momentum (hard limit). With step_s = 0 (single-instant checks)
/// only a wheel already at its limit gets no torque that pushes further.
/// Feed the plant with T_mag_B_Nm (+ disturbances) and tau_wheel_Nm, not with tau_B_Nm, which already
/// contains τ_w ŷ and would count the wheel twice.
ActuatorOutput ApplyActuators(const Eigen::Vector3d& m_cmd_B_Am2, double tau_wheel_cmd_Nm, double wheel_momentum_Nms,
                              const Eigen::Vector3d& B_true_B_T, const ActuatorLimits& limits,
                              double rod_on_fraction = 1.0, double step_s = 0.0);

}  // namespace magsim
