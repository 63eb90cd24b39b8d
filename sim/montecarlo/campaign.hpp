#pragma once
/// One campaign in one output directory: which runs this process owes (its shard, minus those the
/// journal already holds), executing and journaling them, and writing the result files at the end.
/// The thread runner and the MPI runner both drive a CampaignSession.
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "sim/montecarlo/campaign_spec.hpp"
#include "sim/montecarlo/journal.hpp"
#include "sim/io/progress.hpp"

namespace magsim::mc {

/// Runs with index mod count == k (round-robin, so every shard gets a balanced mix of grid cells).
struct Shard {
  long long k{0};
  long long count{1};
};
/// Parses "K/N" with 0 ≤ K < N. Throws InputError naming --shard.
Shard ParseShard(const std::string& text);

/// Most worker threads `--threads` may ask for (each holds a whole scenario; more only oversubscribe).
inline constexpr int kMaxThreads = 1024;

struct CampaignOptions {
  std::string output_dir;
  int threads{0};                 ///< 0 = all hardware threads
  Shard shard;
  bool resume{false};
  std::set<long long> log_runs;   ///< runs that write per-loop logs to DIR/logs/run_<index>/ (each < runs)
  bool progress{true};
};

/// Executes one run of the campaign, with per-loop logs when `options.log_runs` selects it.
std::string ExecuteCampaignRun(const CampaignSpec& spec, const CampaignOptions& options, long long index);

class CampaignSession {
 public:
  /// Creates the output directory and opens (or resumes) the journal. Throws InputError, before the
  /// directory is created when a `log_runs` index is not a run of the campaign.
  CampaignSession(const CampaignSpec& spec, const CampaignOptions& options);

  /// Runs of this shard not yet in the journal, ascending.
  const std::vector<long long>& pending() const { return pending_; }
  long long already_done() const { return shard_runs_ - static_cast<long long>(pending_.size()); }
  /// After SIGINT/SIGTERM: throws Interrupted saying how many runs the journal holds.
  void ThrowIfInterrupted() const;

  /// Executes one run (thread-safe; no shared state).
  std::string Execute(long long index) const { return ExecuteCampaignRun(spec_, options_, index); }
  /// Journals a finished run and advances the progress display (thread-safe).
  void Record(long long index, const std::string& row);
  /// Writes runs.csv, summary.json and histogram.csv; every run of the shard must be recorded.
  void Finish();

 private:
  const CampaignSpec& spec_;
  CampaignOptions options_;
  std::string header_;
  std::unique_ptr<Journal> journal_;
  std::vector<long long> pending_;
  long long shard_runs_{0};
  std::mutex mutex_;
  Progress progress_;
};

/// Runs the session's pending runs on `threads` threads (0 = all hardware threads). Threads take the
/// next pending index from a shared counter, so long and short runs balance out. After SIGINT or
/// SIGTERM (sim/io/interrupt.hpp) no new run starts, and Interrupted is thrown once those under way
/// are journalled. `after_run`, if given, is called by each thread after each of its runs; what it
/// throws stops the campaign the same way (the Python module polls Ctrl-C there, as Python's SIGINT
/// handler is not magsim's) and is rethrown.
void RunOnThreads(CampaignSession& session, int threads, const std::function<void()>& after_run = {});

/// A whole campaign in this process: session, threads, outputs.
void RunCampaign(const CampaignSpec& spec, const CampaignOptions& options);

}  // namespace magsim::mc
