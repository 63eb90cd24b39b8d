#pragma once
/// Section `environment`: how the run's shared surroundings beyond the field are modelled — the
/// Earth's shadow and the neutral atmosphere. The Sun and the illuminated fraction are computed (once
/// per step, shared by every loop) only when a stage that reads them is configured, the density only
/// by the aerodynamic stage; without those stages this section changes nothing.
#include <array>

#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"
#include "environment/atmosphere.hpp"
#include "environment/shadow.hpp"

namespace magsim {

inline constexpr std::array<EnumName<ShadowModel>, 2> kShadowModelNames{
    {{ShadowModel::kCylindrical, "cylindrical"}, {ShadowModel::kConical, "conical"}}};

inline constexpr std::array<EnumName<AtmosphereModel>, 3> kAtmosphereModelNames{
    {{AtmosphereModel::kExponential, "exponential"},
     {AtmosphereModel::kHarrisPriester, "harris_priester"},
     {AtmosphereModel::kConstant, "constant"}}};

struct EnvironmentConfig {
  ShadowModel shadow{ShadowModel::kConical};  ///< Earth shadow model for the illuminated fraction ν
  AtmosphereModel atmosphere{AtmosphereModel::kExponential};  ///< density model of the aerodynamic torque
  bool atmosphere_given{false};
  double density_kg_m3{6.967e-13};            ///< atmosphere: constant [kg/m³] (default: Table 8-4 at 500 km)
  double harris_priester_exponent{2.0};       ///< n of cosⁿ(ψ/2) when not by inclination [-]
  bool harris_priester_keyword{false};        ///< harris_priester_exponent: by_inclination was written
  bool harris_priester_exponent_given{false};
  /// n = 2 + 4 sin²(i) from the orbit's inclination at the epoch: the key absent or by_inclination.
  bool HarrisPriesterByInclination() const { return !harris_priester_exponent_given || harris_priester_keyword; }

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(Enum("shadow", shadow, kShadowModelNames)
          .Doc("Earth shadow: cylindrical (ν ∈ {0, 1}) or conical (umbra and penumbra, ν ∈ [0, 1]); "
               "used only by stages that read the Sun"));
    v(Enum("atmosphere", atmosphere, kAtmosphereModelNames).Given(&atmosphere_given)
          .Doc("density of the aerodynamic torque (disturbances.aerodynamic), at the geodetic height: exponential "
               "(Vallado Table 8-4, static), harris_priester (Montenbruck & Gill's mean-solar-activity table with the "
               "diurnal bulge; reads the Sun), or constant"));
    v.When(atmosphere == AtmosphereModel::kConstant, "atmosphere: constant", [&] {
      v(Number("density_kg_m3", density_kg_m3).Unit(units::kKilogramsPerCubicMetre).In(schema::Range::Closed(0, 2))
            .Doc("the density everywhere (default 6.967e-13: Table 8-4 at 500 km)"));
    });
    v.When(atmosphere == AtmosphereModel::kHarrisPriester, "atmosphere: harris_priester", [&] {
      v(NumberOrKeyword("harris_priester_exponent", harris_priester_exponent, "by_inclination", harris_priester_keyword)
            .Given(&harris_priester_exponent_given)
            .In(schema::Range::Closed(2, 6))
            .Rule("must be within [2, 6], or by_inclination")
            .Doc("n of the bulge's cosⁿ(ψ/2): 2 for low-inclination, 6 for polar orbits; by_inclination = "
                 "2 + 4 sin²(i) with i the orbit's inclination at the epoch (the default)"));
    });
  }
  /// The atmosphere component of these keys; inclination_rad is the orbit's at the epoch (read only
  /// for harris_priester_exponent: by_inclination).
  AtmosphereConfig Atmosphere(double inclination_rad) const {
    AtmosphereConfig a;
    a.model = atmosphere;
    a.constant_density_kg_m3 = density_kg_m3;
    a.harris_priester.cosine_exponent = HarrisPriesterByInclination()
                                            ? HarrisPriesterExponentForInclination(inclination_rad)
                                            : harris_priester_exponent;
    return a;
  }
};

}  // namespace magsim
