#pragma once
#include <CLI/CLI.hpp>

namespace magsim {

/// `magsim config-reference`: prints docs/configuration.md, the reference of every scenario key,
/// generated from the configuration's field lists (sim/config/scenario_config.hpp).
void AddReferenceSubcommand(CLI::App& app);

}  // namespace magsim
