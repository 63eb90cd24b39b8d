#pragma once
/// Section `environment`: how the run's shared surroundings beyond the field are modelled — today
/// the Earth's shadow. The Sun and the illuminated fraction are computed (once per step, shared by
/// every loop) only when a stage that reads them is configured; without one this section changes
/// nothing.
#include <array>

#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "environment/shadow.hpp"

namespace magsim {

inline constexpr std::array<EnumName<ShadowModel>, 2> kShadowModelNames{
    {{ShadowModel::kCylindrical, "cylindrical"}, {ShadowModel::kConical, "conical"}}};

struct EnvironmentConfig {
  ShadowModel shadow{ShadowModel::kConical};  ///< Earth shadow model for the illuminated fraction ν

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(Enum("shadow", shadow, kShadowModelNames)
          .Doc("Earth shadow: cylindrical (ν ∈ {0, 1}) or conical (umbra and penumbra, ν ∈ [0, 1]); "
               "used only by stages that read the Sun"));
  }
};

}  // namespace magsim
