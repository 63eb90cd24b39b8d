#pragma once
/// Section `disturbances`: the environment torques on the plant, each a stage of its own
/// (dynamics/disturbances/registry.hpp), evaluated from the TRUE attitude and environment.
#include <array>

#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

struct DisturbanceConfig {
  bool gravity_gradient{false};                        ///< gravity-gradient torque
  std::array<double, 3> residual_dipole_Am2{0, 0, 0};  ///< body-fixed residual dipole [A·m²]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(Bool("gravity_gradient", gravity_gradient).Doc("gravity-gradient torque 3μ/r⁵ r_B × (J r_B)"));
    v(Vector3("residual_dipole_Am2", residual_dipole_Am2).Unit(units::kAmpereSquareMetres).In(schema::Range::Finite())
          .Doc("body-fixed residual dipole m_res; torque m_res × B_true"));
  }
};

}  // namespace magsim
