#pragma once
/// Section `controller`: the paper's filtered PD law per axis (Section 4.5; pd_controller.hpp) and the
/// control period at which every flight-software stage samples (sensing, estimation, mode, law,
/// allocation; zero-order hold in between).
#include <array>

#include "control/laws/pd_controller.hpp"
#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

/// Where the PD's derivative path looks: at −(measured angle) (no kick at a command step) or at the
/// error, as the paper's C(s) is drawn (a kick P·D·N·Δcommand at each command step).
enum class DerivativeOn { kMeasurement, kError };
inline constexpr std::array<EnumName<DerivativeOn>, 2> kDerivativeOnNames{
    {{DerivativeOn::kMeasurement, "measurement"}, {DerivativeOn::kError, "error"}}};

struct ControllerConfig {
  std::array<PdGains, 3> gains{};      ///< roll, pitch, yaw
  double control_period_s{0.0};        ///< 0 = the integration step; else a whole multiple of it [s]
  DerivativeOn derivative_on{DerivativeOn::kMeasurement};

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(Section("roll", gains[0]));
    v(Section("pitch", gains[1]));
    v(Section("yaw", gains[2]));
    v(Number("control_period_s", control_period_s).Unit(units::kSeconds).In(schema::Range{0.0})
          .Doc("sample period of the flight software; 0 = step_s; a whole multiple of step_s"));
    v(Enum("derivative_on", derivative_on, kDerivativeOnNames)
          .Doc("`error`: the paper's C(s) on the error (derivative kick at command steps); `measurement`: on −angle"));
  }
};

}  // namespace magsim
