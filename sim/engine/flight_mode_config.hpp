#pragma once
/// Configuration of the flight modes (issue 11): the top-level YAML sections `modes`, `bdot` and
/// `unloading`. Without `modes` a run flies today's single PD mode and its outputs do not change.
#include <optional>
#include <string>
#include <vector>

#include "control/bdot.hpp"
#include "control/mode_sequencer.hpp"
#include "control/unloading.hpp"

namespace magsim {

struct BdotConfig {                    // section `bdot`
  BdotVariant variant{BdotVariant::kClassic};
  std::string variant_name{"classic"}; ///< as typed: classic | normalized | bang_bang
  double gain{0.0};                    ///< classic [A·m²·s/T] | normalized [N·m·s]; resolved k* when avanzini_giulietti
  bool gain_avanzini_giulietti{false}; ///< gain: avanzini_giulietti (normalized only): k* set at setup
};

struct FlightModesConfig {
  std::vector<ModeSpec> modes;         ///< section `modes`, flown in order; empty = one PD mode (today's run)
  BdotConfig bdot;                     ///< used by modes with law: bdot
  std::optional<UnloadingParameters> unloading;  ///< section `unloading`: added in pd modes when present
  bool HasBdot() const;
};

class YamlReader;
struct ScenarioConfig;

/// Reads `modes`, `bdot` and `unloading` from the document root into c.flight. Needs the controller
/// period and the actuator limits already read. Throws InputError (file:line:col: key = value: rule).
void ReadFlightModeSections(YamlReader& root, ScenarioConfig& c);

}  // namespace magsim
