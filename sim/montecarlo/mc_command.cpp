#include "mc_command.hpp"

#include <cstdio>
#include <memory>
#include <optional>

#include "core/input_error.hpp"
#include "sim/io/interrupt.hpp"
#include "sim/montecarlo/campaign.hpp"
#include "sim/montecarlo/campaign_spec.hpp"
#include "sim/montecarlo/merge.hpp"
#ifdef MAGSIM_WITH_MPI
#include "sim/montecarlo/mpi_runner.hpp"
#endif

namespace magsim {

void AddMonteCarloSubcommand(CLI::App& app) {
  struct Options {
    std::string config;
    long long runs{0};
    std::string shard{"0/1"};
    std::vector<std::string> sets;
    std::vector<long long> log_runs;
    bool quiet{false};
    mc::CampaignOptions campaign;
    std::vector<std::string> merge_inputs;
    std::string merge_output;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("mc", "Monte Carlo campaign: a base scenario run many times with dispersed keys");
  cmd->add_option("config", o->config, "Campaign YAML, e.g. configs/mc_orbits.yaml");
  CLI::Option* runs_flag = cmd->add_option("--runs", o->runs, "Number of runs, 1 to 10^7 (replaces the file's `runs`)");
  cmd->add_option("--threads", o->campaign.threads, "Worker threads, 0 to 1024 (default 0: all cores; 1 per rank under MPI)");
  cmd->add_option("--shard", o->shard, "Run only shard K of N (0 ≤ K < N): runs with index mod N = K");
  cmd->add_flag("--resume", o->campaign.resume, "Continue the campaign journaled in --output");
  cmd->add_option("--set", o->sets, "Override a scenario key for every run: --set duration_s=600 (repeatable)");
  cmd->add_option("--log-runs", o->log_runs, "Write per-loop logs for these run indices (comma separated; each must be a run of the campaign)")
      ->delimiter(',');
  cmd->add_option("--output", o->campaign.output_dir, "Campaign output directory");
  cmd->add_flag("--quiet", o->quiet, "No progress display");
  cmd->footer(
      "Writes DIR/journal.txt while running (one line per finished run; --resume continues from it),\n"
      "then runs.csv, summary.json and histogram.csv. Results depend only on (seed, run index).\n"
      "Ctrl-C (or SIGTERM): the runs under way stop within a second and no new one starts; the journal\n"
      "keeps every finished run, the exit status is 130 (143); --resume continues (and flies the stopped\n"
      "runs again)."); 

  CLI::App* merge = cmd->add_subcommand("merge", "Combine the output directories of shards into one campaign");
  merge->add_option("inputs", o->merge_inputs, "Shard output directories")->required();
  merge->add_option("--output", o->merge_output, "Merged output directory")->required();
  merge->callback([o] {
    mc::MergeCampaigns(o->merge_inputs, o->merge_output);
    std::fprintf(stderr, "mc merge: wrote %s/runs.csv, summary.json, histogram.csv\n", o->merge_output.c_str());
  });

  cmd->callback([o, merge, runs_flag] {
    if (merge->parsed()) return;
    if (o->config.empty()) throw InputError("mc: the campaign CONFIG.yaml is required");
    if (o->campaign.output_dir.empty()) throw InputError("mc: --output DIR is required");
    if (o->campaign.threads < 0 || o->campaign.threads > mc::kMaxThreads) {
      throw InputError("--threads " + std::to_string(o->campaign.threads) + ": must be within [0, " +
                       std::to_string(mc::kMaxThreads) + "] (0 = all cores)");
    }
    o->campaign.shard = mc::ParseShard(o->shard);
    o->campaign.log_runs = {o->log_runs.begin(), o->log_runs.end()};
    o->campaign.progress = !o->quiet;
    // Given means given: `--runs 0` is refused by the loader, not taken for "use the file's runs".
    const std::optional<long long> runs = runs_flag->count() > 0 ? std::optional<long long>(o->runs) : std::nullopt;
    // Ctrl-C kills at once while the campaign is read and set up (main() installs that), and stops
    // the runs at their next safe point once they fly: the journal keeps the finished ones.
#ifdef MAGSIM_WITH_MPI
    if (mc::LaunchedUnderMpi()) {
      mc::RunCampaignMpi(o->config, o->sets, runs, o->campaign);
      return;
    }
#endif
    const mc::CampaignSpec spec = mc::LoadCampaignSpec(o->config, o->sets, runs);
    mc::RunCampaign(spec, o->campaign);
    if (!o->quiet) std::fprintf(stderr, "mc: wrote %s/runs.csv, summary.json, histogram.csv\n", o->campaign.output_dir.c_str());
  });
}

}  // namespace magsim
