#pragma once
/// `magsim run CONFIG.yaml [--set KEY=VALUE]... [--output DIR]`: runs the closed loop, writes
/// <loop>.csv logs, summary.json and summary.csv into DIR (default results/runs/<config-name>/),
/// each file atomically (sim/outputs/run_writer.hpp), and prints the effort table with the dipole-vs-igrf
/// penalties.
#include <CLI/CLI.hpp>

namespace magsim {

void AddRunSubcommand(CLI::App& app);

}  // namespace magsim
