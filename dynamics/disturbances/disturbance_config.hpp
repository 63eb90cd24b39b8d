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
  bool aerodynamic{false};                             ///< drag torque on the facets (spacecraft.surfaces or box)
  bool aerodynamic_given{false};
  bool solar_radiation{false};                         ///< solar radiation pressure torque on the facets
  bool solar_radiation_given{false};

  /// A source that only the surface model has is on: the per-source torque columns and statistics
  /// are then written (without one, the outputs are those of a run without these keys).
  bool SurfaceForces() const { return aerodynamic || solar_radiation; }

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(Bool("gravity_gradient", gravity_gradient).Doc("gravity-gradient torque 3μ/r⁵ r_B × (J r_B)"));
    v(Vector3("residual_dipole_Am2", residual_dipole_Am2).Unit(units::kAmpereSquareMetres).In(schema::Range::Finite())
          .Doc("body-fixed residual dipole m_res; torque m_res × B_true"));
    v(Bool("aerodynamic", aerodynamic).Given(&aerodynamic_given)
          .Doc("drag torque Σ r_cp × F, F = −½ ρ |v_rel|² C_D A (n̂·v̂) v̂, on the facets facing the flow; needs "
               "spacecraft.surfaces or spacecraft.box; density from environment.atmosphere"));
    v(Bool("solar_radiation", solar_radiation).Given(&solar_radiation_given)
          .Doc("solar radiation pressure torque on the sunlit facets (absorbed, specular, diffuse), times the "
               "illuminated fraction of environment.shadow; needs spacecraft.surfaces or spacecraft.box"));
  }
};

}  // namespace magsim
