#pragma once
/// `magsim mc` over MPI ranks (built only with -DMAGSIM_WITH_MPI=ON). Dynamic master/worker
/// scheduling: rank 0 owns the session (journal, outputs) and hands out one run index at a time to
/// whichever rank asks next, so long and short runs mix; each worker returns the finished row with
/// its next request. Rank 0 also computes on `--threads` local threads (default 1) fed from the same
/// queue; only its main thread calls MPI (MPI_THREAD_FUNNELED). Rows are the same as in a
/// single-process campaign because a row depends only on (seed, run index).
#include <optional>
#include <string>
#include <vector>

#include "sim/montecarlo/campaign.hpp"

namespace magsim::mc {

/// True when the process was started by mpirun/mpiexec or srun (their environment variables), so
/// a plain `magsim mc` never initialises MPI.
bool LaunchedUnderMpi();

/// Loads the campaign on every rank and runs it. Throws InputError on rank 0 for bad input; the
/// other ranks then return quietly (rank 0's message is the one printed).
void RunCampaignMpi(const std::string& config_path, const std::vector<std::string>& cli_overrides,
                    std::optional<long long> runs, const CampaignOptions& options);

}  // namespace magsim::mc
