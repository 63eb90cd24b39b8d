#pragma once
/// The control laws a flight mode can fly (`modes[].law`), as an explicit table: one line per law in
/// law_registry.cpp. A new law is its source pair, its test and that line; `modes[].law` and
/// docs/configuration.md list it from the table.
#include <array>
#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "control/laws/bdot.hpp"
#include "control/laws/control_law.hpp"
#include "control/laws/controller_config.hpp"
#include "control/laws/momentum_bias_sections.hpp"
#include "control/laws/quaternion_pd_section.hpp"
#include "control/laws/rod_limits.hpp"

namespace magsim {

/// What a law is for: the mode sequence reports the end of the first detumbling mode as the
/// detumble time, and wheel unloading runs in pointing modes. The detumbling laws (bdot, spin_up)
/// are those that command B-dot through the rods and read the `bdot` section.
enum class LawRole { kDetumble, kPointing };

/// Everything a law may be built from (filled once per loop by the engine).
struct LawContext {
  const ControllerConfig& controller;     ///< the PD gains and derivative path
  double control_period_s;                ///< T_s [s]
  Eigen::Vector3d initial_attitude_rad;   ///< roll, pitch, yaw of B relative to O at t = 0 [rad]
  BdotParameters bdot;                    ///< variant, resolved gain and T_s
  RodSet rods;                            ///< the rods a directly commanded dipole must fit
  const QuaternionPdSection& quaternion_pd;  ///< the quaternion law's gains and target
  Eigen::Matrix3d inertia_kgm2;           ///< the body inertia the laws' inertia-scaled gains use [kg·m²]
  const SpinUpSection& spin_up;           ///< the spin_up law's wheel bias, gain and torque limit
  const MomentumBiasSection& momentum_bias;  ///< the momentum_bias law's bias and gains
};

struct ControlLawEntry {
  std::string_view name;   ///< the word of `modes[].law`
  std::string_view doc;
  LawRole role;
  std::unique_ptr<ControlLaw> (*make)(const LawContext& context);
};

extern const std::array<ControlLawEntry, 5> kControlLaws;

/// The registry entry named `name` (an always-on check that it exists: names come from the table).
const ControlLawEntry& LawNamed(std::string_view name);

}  // namespace magsim
