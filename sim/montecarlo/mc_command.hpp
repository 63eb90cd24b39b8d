#pragma once
/// `magsim mc CONFIG.yaml [--runs N] [--threads N] [--shard K/N] [--resume] [--set KEY=VALUE]...
///  [--log-runs I,J,…] --output DIR` and `magsim mc merge --output DIR DIR1 DIR2 …`
/// (docs/montecarlo.md). Under mpirun/srun in a -DMAGSIM_WITH_MPI=ON build, runs are distributed over
/// the ranks and rank 0 writes the outputs.
#include <CLI/CLI.hpp>

namespace magsim {

void AddMonteCarloSubcommand(CLI::App& app);

}  // namespace magsim
